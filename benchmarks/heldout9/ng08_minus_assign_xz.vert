#version 410 core
// heldout: fail term_mismatch
// line: E -= 2.0 * k1 * sh[7] * x * z;
// why: step-by-step sums; the L21 line keeps the "-=" of the k5 line it was copied from

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  vec3 E = k4 * sh[0];
  E -= k5 * sh[6];
  E -= 2.0 * k1 * sh[7] * x * z;
  E += k3 * sh[6] * z * z;
  E += k1 * sh[8] * (x * x - y * y);
  E += 2.0 * k1 * sh[4] * x * y;
  E += 2.0 * k1 * sh[5] * y * z;
  E += 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z);

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
