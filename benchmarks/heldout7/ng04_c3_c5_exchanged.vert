#version 410 core
// heldout: fail term_mismatch
// line: vec3 tZZ = C5 * sh[6] * z * z; | vec3 tConst = C4 * sh[0] - C3 * sh[6];
// debatable: the two constants are exchanged on two lines; either edit alone does not fix it
// why: the table's c3 and c5 exchanged: c5 on the z^2 term, c3 subtracted
#define C1 0.429043
#define C2 0.511664
#define C3 0.743125
#define C4 0.886227
#define C5 0.247708

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x;
  float y = n.y;
  float z = n.z;

  vec3 tXXYY = C1 * sh[8] * (x * x - y * y);
  vec3 tZZ = C5 * sh[6] * z * z;
  vec3 tConst = C4 * sh[0] - C3 * sh[6];
  vec3 tCross = 2.0 * C1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z);
  vec3 tLin = 2.0 * C2 * (sh[3] * x + sh[1] * y + sh[2] * z);

  idiff = kdiff * (tXXYY + tZZ + tConst + tCross + tLin);
  gl_Position = mc * pv;
}
