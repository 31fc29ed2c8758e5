// expect: normal_vector @ vec3 c = sh_irradiance(lv);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec4 pl = vec4(3.0, 4.0, 5.0, 1.0);
const vec3 kdiff = vec3(0.8);
vec3 sh_irradiance(vec3 d)
{
  float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;
  return c4 * sh[0] + 2.0 * c2 * (sh[3] * d.x + sh[1] * d.y + sh[2] * d.z)
       + 2.0 * c1 * (sh[4] * d.x * d.y + sh[5] * d.y * d.z + sh[7] * d.x * d.z)
       + c3 * sh[6] * d.z * d.z - c5 * sh[6] + c1 * sh[8] * (d.x * d.x - d.y * d.y);
}
void main(void)
{
  vec4 p = mw * pv;
  vec3 nn = normalize((mg * nv).xyz);
  // 光源方向
  vec3 lv = normalize((pl * p.w - p * pl.w).xyz);
  vec3 c = sh_irradiance(lv);
  idiff = kdiff * c;
  gl_Position = mc * pv;
}
