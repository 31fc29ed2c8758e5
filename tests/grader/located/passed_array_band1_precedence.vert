// expect: term_mismatch @ e += 2.0 * k2 * coef[3] * v.x + coef[1] * v.y + coef[2] * v.z;
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
vec3 irradianceOf(const in vec3 coef[10], const in vec3 v)
{
  const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
  vec3 e = k4 * coef[0] - k5 * coef[6];
  e += 2.0 * k2 * coef[3] * v.x + coef[1] * v.y + coef[2] * v.z;
  e += k1 * coef[8] * (v.x * v.x - v.y * v.y) + k3 * coef[6] * v.z * v.z;
  e += 2.0 * k1 * (coef[4] * v.x * v.y + coef[7] * v.x * v.z + coef[5] * v.y * v.z);
  return e;
}
void main(void)
{
  idiff = kdiff * irradianceOf(sh, normalize((mg * nv).xyz));
  gl_Position = mc * pv;
}
