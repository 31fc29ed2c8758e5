// expect: extra_term @ #define SQDIFF(u, v) u * u - v * v
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8);
const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
#define SQDIFF(u, v) u * u - v * v

void main(void)
{
  vec3 N = normalize((mg * nv).xyz);
  vec3 e = k4 * sh[0] + 2.0 * k2 * (sh[3] * N.x + sh[1] * N.y + sh[2] * N.z)
         + k1 * sh[8] * SQDIFF(N.x, N.y) + k3 * sh[6] * N.z * N.z - k5 * sh[6]
         + 2.0 * k1 * (sh[4] * N.x * N.y + sh[7] * N.x * N.z + sh[5] * N.y * N.z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
