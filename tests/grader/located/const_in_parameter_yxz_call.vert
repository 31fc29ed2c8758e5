// expect: normal_vector @ idiff = kdiff * light(nrm.yxz);
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
vec3 light(const in vec3 d)
{
  vec3 e = 0.886227 * sh[0] - 0.247708 * sh[6] + 0.743125 * sh[6] * d.z * d.z;
  e += 1.023328 * (sh[3] * d.x + sh[1] * d.y + sh[2] * d.z);
  e += 0.858086 * (sh[4] * d.x * d.y + sh[7] * d.x * d.z + sh[5] * d.y * d.z);
  e += 0.429043 * sh[8] * (d.x * d.x - d.y * d.y);
  return e;
}
void main(void)
{
  vec3 nrm = normalize((mg * nv).xyz);
  idiff = kdiff * light(nrm.yxz);
  gl_Position = mc * pv;
}
