// expect: term_mismatch @ const float k1 = 3 / 7;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float k1 = 3 / 7;
const float k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
const vec3 kdiff = vec3(0.8);
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float w[9] = float[](k4, 2.0 * k2 * n.y, 2.0 * k2 * n.z, 2.0 * k2 * n.x,
                       2.0 * k1 * n.x * n.y, 2.0 * k1 * n.y * n.z, k3 * n.z * n.z - k5,
                       2.0 * k1 * n.x * n.z, k1 * (n.x * n.x - n.y * n.y));
  vec3 e = vec3(0.0);
  for (int i = 0; i < 9; ++i) e += w[i] * sh[i];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
