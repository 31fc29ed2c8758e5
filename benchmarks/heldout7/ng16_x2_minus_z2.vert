#version 410 core
// heldout: fail term_mismatch
// line: vec3 t22 = K1 * sh[8] * (nx * nx - nz * nz);
// why: the L22 polynomial typed x^2 - z^2 instead of x^2 - y^2
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float K1 = 0.429043, K2 = 0.511664, K3 = 0.743125, K4 = 0.886227, K5 = 0.247708;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float nx = n.x, ny = n.y, nz = n.z;

  vec3 t22 = K1 * sh[8] * (nx * nx - nz * nz);
  vec3 t20 = K3 * sh[6] * nz * nz - K5 * sh[6];
  vec3 t00 = K4 * sh[0];
  vec3 t2x = 2.0 * K1 * (sh[4] * nx * ny + sh[7] * nx * nz + sh[5] * ny * nz);
  vec3 t1x = 2.0 * K2 * (sh[3] * nx + sh[1] * ny + sh[2] * nz);

  idiff = kdiff * (t22 + t20 + t00 + t2x + t1x);
  gl_Position = mc * pv;
}
