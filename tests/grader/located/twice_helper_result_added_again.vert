// expect: term_mismatch @ col += quadratic(dir);
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
vec3 linear(vec3 d)
{
  return 1.023328 * (sh[1] * d.y + sh[2] * d.z + sh[3] * d.x);
}
vec3 quadratic(vec3 d)
{
  return 0.429043 * sh[8] * (d.x * d.x - d.y * d.y) + 0.743125 * sh[6] * d.z * d.z - 0.247708 * sh[6]
       + 0.858086 * (sh[4] * d.x * d.y + sh[7] * d.x * d.z + sh[5] * d.y * d.z);
}
void main(void)
{
  vec3 dir = normalize((mg * nv).xyz);
  vec3 col = 0.886227 * sh[0];
  col += quadratic(dir);
  col += linear(dir);
  col += quadratic(dir);
  idiff = kdiff * col;
  gl_Position = mc * pv;
}
