// expect: link_error @ out vec3 iDif;
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 iDif;
const float C1 = 0.429043;
const float C2 = 0.511664;
const float C3 = 0.743125;
const float C4 = 0.886227;
const float C5 = 0.247708;

vec3 bandOne(vec3 d)
{
  return 2.0 * C2 * (sh[3] * d.x + sh[1] * d.y + sh[2] * d.z);
}

vec3 bandTwo(vec3 d)
{
  vec3 s = 2.0 * C1 * (sh[4] * d.x * d.y + sh[7] * d.x * d.z + sh[5] * d.y * d.z);
  return s + C1 * sh[8] * (d.x * d.x - d.y * d.y) + C3 * sh[6] * d.z * d.z - C5 * sh[6];
}

void main(void)
{
  vec3 normal = normalize(mat3(mg) * nv.xyz);
  iDif = kdiff * (C4 * sh[0] + bandOne(normal) + bandTwo(normal));
  gl_Position = mc * pv;
}
