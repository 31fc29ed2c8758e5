#version 410 core
// heldout: pass
// why: the sum regrouped by x, y and z (Horner-like); the same polynomial

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  vec3 constant = k4 * sh[0] - k5 * sh[6];
  vec3 alongX = 2.0 * k2 * sh[3] + k1 * sh[8] * x + 2.0 * k1 * sh[4] * y + 2.0 * k1 * sh[7] * z;
  vec3 alongY = 2.0 * k2 * sh[1] - k1 * sh[8] * y + 2.0 * k1 * sh[5] * z;
  vec3 alongZ = 2.0 * k2 * sh[2] + k3 * sh[6] * z;

  vec3 e = constant + x * alongX + y * alongY + z * alongZ;

  idiff = kdiff * e;
  gl_Position = mc * pv;
}
