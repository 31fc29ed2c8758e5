// expect: pass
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
  const vec2 wsq = vec2(0.429043, 0.743125);   // weights of (x^2 - y^2) and z^2
  vec4 h = vec4(n, 1.0);
  vec4 wlin = vec4(1.023328, 1.023328, 1.023328, 0.886227);
  vec3 e = vec3(0.0);
  for (int c = 0; c < 3; c++)
    e[c] = dot(h * wlin, vec4(sh[3][c], sh[1][c], sh[2][c], sh[0][c])) - 0.247708 * sh[6][c];
  e += 0.858086 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z);
  e += wsq.x * sh[8] * (n.x * n.x - n.y * n.y) + wsq.y * sh[6] * n.z * n.z;
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
