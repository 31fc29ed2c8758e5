// expect: term_mismatch @ vec3 e = lin(n, -1.023328) + quad(n, 0.858086);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
vec3 lin(vec3 d, float w) { return w * (sh[3] * d.x + sh[1] * d.y + sh[2] * d.z); }
vec3 quad(vec3 d, float w)
{
  return w * (sh[4] * d.x * d.y + sh[5] * d.y * d.z + sh[7] * d.x * d.z)
       + 0.743125 * sh[6] * d.z * d.z + 0.429043 * sh[8] * (d.x * d.x - d.y * d.y);
}
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = lin(n, -1.023328) + quad(n, 0.858086);
  e += 0.886227 * sh[0] - 0.247708 * sh[6];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
