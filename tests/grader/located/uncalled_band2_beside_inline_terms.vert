// expect: term_mismatch @ vec3 irr = 0.886227 * sh[0] - 0.247708 * sh[6]
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
vec3 quadratic(vec3 d)
{
  vec3 q = 0.858086 * (sh[4] * d.x * d.y + sh[5] * d.y * d.z + sh[7] * d.x * d.z);
  q += 0.743125 * sh[6] * d.z * d.z + 0.429043 * sh[8] * (d.x * d.x - d.y * d.y);
  return q;
}
void main(void)
{
  vec3 d = normalize((mg * nv).xyz);
  vec3 irr = 0.886227 * sh[0] - 0.247708 * sh[6]
           + 1.023328 * (sh[1] * d.y + sh[2] * d.z + sh[3] * d.x);
  idiff = kdiff * irr;
  gl_Position = mc * pv;
}
