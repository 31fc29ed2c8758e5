// expect: term_mismatch @ const float K[5] = float[5](k3, k2, k1, k4, k5);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
const float K[5] = float[5](k3, k2, k1, k4, k5);
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = K[3] * sh[0] - K[4] * sh[6];
  e += 2.0 * K[1] * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  e += 2.0 * K[0] * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z);
  e += K[2] * sh[6] * n.z * n.z + K[0] * sh[8] * (n.x * n.x - n.y * n.y);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
