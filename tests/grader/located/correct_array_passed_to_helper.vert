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
vec3 irradianceOf(in vec3 L[10], in vec3 v)
{
  vec3 e = 0.886227 * L[0] - 0.247708 * L[6];
  e += 1.023328 * (L[3] * v.x + L[1] * v.y + L[2] * v.z);
  e += 0.429043 * L[8] * (v.x * v.x - v.y * v.y) + 0.743125 * L[6] * v.z * v.z;
  e += 0.858086 * (L[4] * v.x * v.y + L[7] * v.x * v.z + L[5] * v.y * v.z);
  return e;
}
void main(void)
{
  idiff = kdiff * irradianceOf(sh, normalize((mg * nv).xyz));
  gl_Position = mc * pv;
}
