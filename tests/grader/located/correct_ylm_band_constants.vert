// expect: pass
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float PI = 3.14159265;
const float A0 = PI;
const float A1 = 2.0 / 3.0 * PI;
const float A2 = PI / 4.0;
const vec3 kdiff = vec3(0.8);
vec3 irradiance(vec3 n)
{
  // Y_lm の定数
  vec3 e = A0 * 0.282095 * sh[0];
  e += A1 * 0.488603 * (sh[1] * n.y + sh[2] * n.z + sh[3] * n.x);
  e += A2 * 1.092548 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z);
  e += A2 * 0.315392 * sh[6] * (3.0 * n.z * n.z - 1.0);
  e += A2 * 0.546274 * sh[8] * (n.x * n.x - n.y * n.y);
  return e;
}
void main()
{
  vec3 n = normalize((mg * nv).xyz);
  idiff = kdiff * irradiance(n);
  gl_Position = mc * pv;
}
