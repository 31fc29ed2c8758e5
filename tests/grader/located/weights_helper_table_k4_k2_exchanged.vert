// expect: term_mismatch @ float wt[9] = float[9](2.0 * k2, k4, 2.0 * k2, 2.0 * k2,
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
vec3 sum9(vec3 n)
{
  float wt[9] = float[9](2.0 * k2, k4, 2.0 * k2, 2.0 * k2,
                         2.0 * k1, 2.0 * k1, k3, 2.0 * k1, k1);
  float bs[9] = float[9](1.0, n.y, n.z, n.x, n.x * n.y, n.y * n.z, n.z * n.z, n.x * n.z, n.x * n.x - n.y * n.y);
  vec3 s = -k5 * sh[6];
  for (int j = 0; j < 9; ++j) { s += wt[j] * bs[j] * sh[j]; }
  return s;
}
void main(void)
{
  idiff = kdiff * sum9(normalize((mg * nv).xyz));
  gl_Position = mc * pv;
}
