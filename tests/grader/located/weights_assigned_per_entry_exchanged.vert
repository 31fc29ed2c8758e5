// expect: term_mismatch @ w[6] = k1; || w[8] = k3;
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
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float w[9];
  w[0] = k4;
  w[1] = 2.0 * k2; w[2] = 2.0 * k2; w[3] = 2.0 * k2;
  w[4] = 2.0 * k1; w[5] = 2.0 * k1;
  w[6] = k1;
  w[7] = 2.0 * k1;
  w[8] = k3;
  float Y[9] = float[9](1.0, n.y, n.z, n.x, n.x * n.y, n.y * n.z, n.z * n.z, n.x * n.z, n.x * n.x - n.y * n.y);
  vec3 e = -k5 * sh[6];
  for (int i = 0; i < 9; i++) e += w[i] * Y[i] * sh[i];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
