#version 410 core
// heldout: fail term_mismatch
// line: float b21 = x * y;
// why: the L21 basis value typed x*y (copied from the line above) instead of x*z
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
  float x = n.x, y = n.y, z = n.z;

  float b2m2 = x * y;
  float b21 = x * y;
  float b2m1 = y * z;
  float b22 = x * x - y * y;
  float b20 = z * z;

  vec3 e = 0.429043 * sh[8] * b22
         + 0.743125 * sh[6] * b20
         + 0.886227 * sh[0]
         - 0.247708 * sh[6]
         + 0.858086 * (sh[4] * b2m2 + sh[7] * b21 + sh[5] * b2m1)
         + 1.023328 * (sh[3] * x + sh[1] * y + sh[2] * z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
