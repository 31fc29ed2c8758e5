// expect: term_mismatch @ e += t2m2 + t2m1 + t2m1;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 t00 = k4 * sh[0];
  vec3 t1m1 = 2.0 * k2 * sh[1] * y;
  vec3 t10 = 2.0 * k2 * sh[2] * z;
  vec3 t11 = 2.0 * k2 * sh[3] * x;
  vec3 t2m2 = 2.0 * k1 * sh[4] * x * y;
  vec3 t2m1 = 2.0 * k1 * sh[5] * y * z;
  vec3 t20 = k3 * sh[6] * z * z - k5 * sh[6];
  vec3 t21 = 2.0 * k1 * sh[7] * x * z;
  vec3 t22 = k1 * sh[8] * (x * x - y * y);
  vec3 e = t00 + t1m1 + t10 + t11;
  e += t2m2 + t2m1 + t2m1;
  e += t21 + t22;
  idiff = vec3(0.8) * e;
  gl_Position = mc * pv;
}
