// expect: term_mismatch @ for (int m = 1; m < b1.length(); m++)
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = 0.886227 * sh[0] - 0.247708 * sh[6];
  float b1[3] = float[3](n.y, n.z, n.x);
  for (int m = 1; m < b1.length(); m++)
    e += 1.023328 * b1[m - 1] * sh[m];
  e += 0.858086 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z);
  e += 0.743125 * sh[6] * n.z * n.z + 0.429043 * sh[8] * (n.x * n.x - n.y * n.y);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
