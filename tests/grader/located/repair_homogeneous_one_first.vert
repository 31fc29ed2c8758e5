// expect: term_mismatch @ vec4 h = vec4(1.0, n);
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
  vec4 h = vec4(1.0, n);
  vec4 wlin = vec4(1.023328, 1.023328, 1.023328, 0.886227);   // x, y, z, then the constant
  vec3 e;
  for (int c = 0; c < 3; c++)
  {
    vec4 lin = vec4(sh[3][c], sh[1][c], sh[2][c], sh[0][c]);
    e[c] = dot(h * wlin, lin)
         + 0.858086 * (sh[4][c] * n.x * n.y + sh[5][c] * n.y * n.z + sh[7][c] * n.x * n.z)
         + 0.743125 * sh[6][c] * n.z * n.z + 0.429043 * sh[8][c] * (n.x * n.x - n.y * n.y)
         - 0.247708 * sh[6][c];
  }
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
