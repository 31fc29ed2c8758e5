// expect: term_mismatch @ i == 6 ? x * z
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8);
const float c1 = 0.429043;
const float c2 = 0.511664;
const float c3 = 0.743125;
const float c4 = 0.886227;
const float c5 = 0.247708;

float w(int i)
{
  return i == 0 ? c4 : i <= 3 ? 2.0 * c2 : i == 6 ? c3 : i == 8 ? c1 : 2.0 * c1;
}

float y(int i, vec3 n)
{
  float x = n.x, yy = n.y, z = n.z;
  return i == 0 ? 1.0 : i == 1 ? yy : i == 2 ? z : i == 3 ? x
       : i == 4 ? x * yy : i == 5 ? yy * z : i == 6 ? x * z
       : i == 7 ? x * z : x * x - yy * yy;
}

vec3 irradiance(vec3 n)
{
  vec3 e = -c5 * sh[6];
  for (int i = 0; i < 9; ++i)
    e += w(i) * y(i, n) * sh[i];
  return e;
}

void main(void)
{
  vec3 normal = normalize((mg * nv).xyz);
  idiff = kdiff * irradiance(normal);
  gl_Position = mc * pv;
}
