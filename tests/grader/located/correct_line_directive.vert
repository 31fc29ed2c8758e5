// expect: pass
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
#line 1
void main(void)
{
  float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
  vec4 m = mg * nv;
  vec3 N = normalize(m.xyz);
  vec3 E = k4 * sh[0] - k5 * sh[6] + k3 * sh[6] * N.z * N.z;
  E += 2.0 * k2 * (sh[3] * N.x + sh[1] * N.y + sh[2] * N.z);
  E += 2.0 * k1 * (sh[4] * N.x * N.y + sh[7] * N.x * N.z + sh[5] * N.y * N.z);
  E += k1 * sh[8] * (N.x * N.x - N.y * N.y);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
