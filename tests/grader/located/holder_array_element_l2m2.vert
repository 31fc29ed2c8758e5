// expect: term_mismatch @ L[4] = sh[5];
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
#define K1 0.429043
#define K2 0.511664
void main(void)
{
  vec3 L[9];
  for (int i = 0; i < 9; ++i) L[i] = vec3(0.0);
  L[0] = sh[0]; L[1] = sh[1]; L[2] = sh[2]; L[3] = sh[3];
  L[4] = sh[5];
  L[5] = sh[5]; L[6] = sh[6]; L[7] = sh[7]; L[8] = sh[8];
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = 0.886227 * L[0] - 0.247708 * L[6] + 0.743125 * L[6] * n.z * n.z
         + 2.0 * K2 * (L[3] * n.x + L[1] * n.y + L[2] * n.z)
         + 2.0 * K1 * (L[4] * n.x * n.y + L[5] * n.y * n.z + L[7] * n.x * n.z)
         + K1 * L[8] * (n.x * n.x - n.y * n.y);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
