// expect: pass
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
float channel(vec3 n, int c)
{
  int j = c;
  float v = 0.886227 * sh[0][j];
  v += 1.023328 * (sh[3][j] * n.x + sh[1][j] * n.y + sh[2][j] * n.z);
  v += 0.858086 * (sh[4][j] * n.x * n.y + sh[7][j] * n.x * n.z + sh[5][j] * n.y * n.z);
  v += 0.429043 * sh[8][j] * (n.x * n.x - n.y * n.y);
  v += 0.743125 * sh[6][j] * n.z * n.z - 0.247708 * sh[6][j];
  return v;
}
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e;
  for (int k = 2; k >= 0; k--)
  {
    e[k] = channel(n, k);
  }
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
