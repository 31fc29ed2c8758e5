// expect: term_mismatch @ float nxy = n.x * n.z;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float nxy = n.x * n.z;
  float nxz = n.x * n.z;
  float nyz = n.y * n.z;
  vec3 e = k4 * sh[0] - k5 * sh[6] + k3 * sh[6] * n.z * n.z + k1 * sh[8] * (n.x * n.x - n.y * n.y)
         + 2.0 * k1 * (sh[4] * nxy + sh[7] * nxz + sh[5] * nyz)
         + 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  idiff = vec3(0.8) * e;
  gl_Position = mc * pv;
}
