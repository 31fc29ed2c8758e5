// expect: channel_mismatch @ for (int ch = 0; ch <= 1; ch++)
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
  vec3 n = normalize((mg * nv).xyz);
  vec3 result = vec3(0.0);
  for (int ch = 0; ch <= 1; ch++)
  {
    float v = 0.886227 * sh[0][ch] - 0.247708 * sh[6][ch];
    v += 1.023328 * (sh[1][ch] * n.y + sh[2][ch] * n.z + sh[3][ch] * n.x);
    v += 0.858086 * (sh[4][ch] * n.x * n.y + sh[5][ch] * n.y * n.z + sh[7][ch] * n.x * n.z);
    v += 0.743125 * sh[6][ch] * n.z * n.z + 0.429043 * sh[8][ch] * (n.x * n.x - n.y * n.y);
    result[ch] = v;
  }
  idiff = kdiff * result;
  gl_Position = mc * pv;
}
