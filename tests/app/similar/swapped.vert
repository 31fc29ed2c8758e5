#version 410 core
// SH irradiance (homework 10)
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void) {
  /* constants first, in another order */
  const float k5 = 0.247708;
  const float k3 = 0.743125;
  const float k1 = 0.429043;
  const float k4 = 0.886227;
  const float k2 = 0.511664;
  vec3 n = normalize((mg * nv).xyz);
  // the terms of the sum reordered, the factors of each product too
  vec3 irradiance = k2 * 2.0 * (n.z * sh[2] + sh[1] * n.y + n.x * sh[3]) + sh[0] * k4 - sh[6] * k5 + 2.0 * k1 * (n.y * n.z * sh[5] + sh[4] * n.x * n.y + n.x * n.z * sh[7]) + sh[6] * k3 * n.z * n.z + sh[8] * k1 * (-n.y * n.y + n.x * n.x);
  gl_Position = mc * pv; idiff = irradiance * kdiff;
}
