// expect: channel_mismatch @ total.g += 0.886227 * sh[0][ch] - 0.247708 * sh[6][ch];
#version 410 core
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
  vec3 v = normalize((mg * nv).xyz);
  vec3 total = vec3(0.0);
  int ch = 0;
  while (ch < 3)
  {
    total.g += 0.886227 * sh[0][ch] - 0.247708 * sh[6][ch];
    total.g += 1.023328 * (sh[1][ch] * v.y + sh[2][ch] * v.z + sh[3][ch] * v.x);
    total.g += 0.858086 * (sh[4][ch] * v.x * v.y + sh[5][ch] * v.y * v.z + sh[7][ch] * v.x * v.z);
    total.g += 0.743125 * sh[6][ch] * v.z * v.z + 0.429043 * sh[8][ch] * (v.x * v.x - v.y * v.y);
    ch++;
  }
  idiff = kdiff * total;
  gl_Position = mc * pv;
}
