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
vec3 band1(const in vec3 v, const in float w)
{
  return w * (sh[3] * v.x + sh[1] * v.y + sh[2] * v.z);
}
vec3 band2(const in vec3 v)
{
  return 0.429043 * sh[8] * (v.x * v.x - v.y * v.y) + 0.743125 * sh[6] * v.z * v.z - 0.247708 * sh[6]
       + 0.858086 * (sh[4] * v.x * v.y + sh[7] * v.x * v.z + sh[5] * v.y * v.z);
}
void main(void)
{
  vec3 v = normalize((mg * nv).xyz);
  idiff = kdiff * (0.886227 * sh[0] + band1(v, 1.023328) + band2(v));
  gl_Position = mc * pv;
}
