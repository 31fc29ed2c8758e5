// expect: channel_mismatch @ for (int k = 0; k < 1; ++k)
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
float channel(int k, vec3 n)
{
  return 0.886227 * sh[0][k] - 0.247708 * sh[6][k]
       + 1.023328 * (sh[1][k] * n.y + sh[2][k] * n.z + sh[3][k] * n.x)
       + 0.858086 * (sh[4][k] * n.x * n.y + sh[5][k] * n.y * n.z + sh[7][k] * n.x * n.z)
       + 0.743125 * sh[6][k] * n.z * n.z + 0.429043 * sh[8][k] * (n.x * n.x - n.y * n.y);
}
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 irr;
  irr = vec3(0.0);
  for (int k = 0; k < 1; ++k)
    irr[k] = channel(k, n);
  idiff = kdiff * irr;
  gl_Position = mc * pv;
}
