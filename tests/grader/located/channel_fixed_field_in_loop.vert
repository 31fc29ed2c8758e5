// expect: channel_mismatch @ e.r = 0.886227 * sh[0][c]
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
  vec3 e = vec3(0.0);
  for (int c = 0; c < 3; c++) {
    e.r = 0.886227 * sh[0][c] - 0.247708 * sh[6][c]
        + 1.023328 * (sh[1][c] * n.y + sh[2][c] * n.z + sh[3][c] * n.x)
        + 0.858086 * (sh[4][c] * n.x * n.y + sh[5][c] * n.y * n.z + sh[7][c] * n.x * n.z)
        + 0.743125 * sh[6][c] * n.z * n.z + 0.429043 * sh[8][c] * (n.x * n.x - n.y * n.y);
  }
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
