// expect: term_mismatch @ vec3 t5 = 2.0 * k1 * sh[4] * y * z;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
void main(void)
{
  const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  // 一項ずつ
  vec3 t0 = k4 * sh[0];
  vec3 t1 = 2.0 * k2 * sh[1] * y;
  vec3 t2 = 2.0 * k2 * sh[2] * z;
  vec3 t3 = 2.0 * k2 * sh[3] * x;
  vec3 t4 = 2.0 * k1 * sh[4] * x * y;
  vec3 t5 = 2.0 * k1 * sh[4] * y * z;
  vec3 t6 = k3 * sh[6] * z * z - k5 * sh[6];
  vec3 t7 = 2.0 * k1 * sh[7] * x * z;
  vec3 t8 = k1 * sh[8] * (x * x - y * y);
  idiff = kdiff * (t0 + t1 + t2 + t3 + t4 + t5 + t6 + t7 + t8);
  gl_Position = mc * pv;
}
