#version 410 core
// heldout: fail term_mismatch
// line: vec3 E = C1 * sh[4] * (x * x - y * y) | + 2.0 * C1 * (sh[8] * x * y
// debatable: the two exchanged coefficients sit on two lines; either is right
// why: L2-2 (sh[4]) and L22 (sh[8]) exchanged: the "-2" and "2" mixed up

#define C1 0.429043
#define C2 0.511664
#define C3 0.743125
#define C4 0.886227
#define C5 0.247708

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 E = C1 * sh[4] * (x * x - y * y) + C3 * sh[6] * z * z + C4 * sh[0] - C5 * sh[6]
         + 2.0 * C1 * (sh[8] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 2.0 * C2 * (sh[3] * x + sh[1] * y + sh[2] * z);
  idiff = vec3(0.8) * E;
  gl_Position = mc * pv;
}
