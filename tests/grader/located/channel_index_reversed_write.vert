// expect: channel_mismatch @ col[2 - i] = 0.886227 * sh[0][i]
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
  vec3 col = vec3(0.0);
  for (int i = 0; i < 3; i++)
  {
    col[2 - i] = 0.886227 * sh[0][i]
               + 1.023328 * (sh[3][i] * n.x + sh[1][i] * n.y + sh[2][i] * n.z)
               + 0.858086 * (sh[4][i] * n.x * n.y + sh[7][i] * n.x * n.z + sh[5][i] * n.y * n.z)
               + 0.429043 * sh[8][i] * (n.x * n.x - n.y * n.y)
               + 0.743125 * sh[6][i] * n.z * n.z - 0.247708 * sh[6][i];
  }
  idiff = kdiff * col;
  gl_Position = mc * pv;
}
