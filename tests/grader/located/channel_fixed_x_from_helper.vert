// expect: channel_mismatch @ col.x = oneChannel(k, m);
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
float oneChannel(int k, vec3 m)
{
  float c0 = 0.886227 * sh[0][k] - 0.247708 * sh[6][k];
  float c1 = 1.023328 * (sh[1][k] * m.y + sh[2][k] * m.z + sh[3][k] * m.x);
  float c2 = 0.858086 * (sh[4][k] * m.x * m.y + sh[5][k] * m.y * m.z + sh[7][k] * m.x * m.z)
           + 0.743125 * sh[6][k] * m.z * m.z + 0.429043 * sh[8][k] * (m.x * m.x - m.y * m.y);
  return c0 + c1 + c2;
}
void main(void)
{
  vec3 m = normalize((mg * nv).xyz);
  vec3 col = vec3(0.0);
  for (int k = 0; k < 3; ++k)
    col.x = oneChannel(k, m);
  idiff = kdiff * col;
  gl_Position = mc * pv;
}
