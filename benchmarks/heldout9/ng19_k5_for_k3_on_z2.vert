#version 410 core
// heldout: fail term_mismatch
// line: vec3 t20 = k5 * sh[6] * z * z - k5 * sh[6];
// why: the L20 terms grouped as one temporary, k5 typed for k3 on z^2

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  const float k1 = 0.429043;
  const float k2 = 0.511664;
  const float k3 = 0.743125;
  const float k4 = 0.886227;
  const float k5 = 0.247708;
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  vec3 t00 = k4 * sh[0];
  vec3 t20 = k5 * sh[6] * z * z - k5 * sh[6];
  vec3 t22 = k1 * sh[8] * (x * x - y * y);
  vec3 tx = 2.0 * k1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z);
  vec3 t1 = 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z);
  idiff = kdiff * (t00 + t20 + t22 + tx + t1);
  gl_Position = mc * pv;
}
