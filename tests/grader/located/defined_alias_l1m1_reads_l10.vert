// expect: term_mismatch @ vec3 L1m1 = sh[2];
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;

void main(void)
{
  vec3 N = normalize((mg * nv).xyz);
  vec3 L00 = sh[0];
  vec3 L1m1 = sh[2];
  vec3 L10 = sh[2];
  vec3 L11 = sh[3];
  vec3 e = k4 * L00 + 2.0 * k2 * (L11 * N.x + L1m1 * N.y + L10 * N.z)
         + k1 * sh[8] * (N.x * N.x - N.y * N.y) + k3 * sh[6] * N.z * N.z - k5 * sh[6]
         + 2.0 * k1 * (sh[4] * N.x * N.y + sh[7] * N.x * N.z + sh[5] * N.y * N.z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
