#version 410 core
// heldout: fail term_mismatch
// line: vec3 b2 = 2.0 * k1 * (sh[4] * x * y + sh[5] * y * z)
// why: the L21 xz cross term left out of the band-2 bracket
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

void main(void)
{
  const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  vec3 b0 = k4 * sh[0];
  vec3 b1 = 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z);
  vec3 b2 = 2.0 * k1 * (sh[4] * x * y + sh[5] * y * z)
          + k1 * sh[8] * (x * x - y * y)
          + k3 * sh[6] * z * z - k5 * sh[6];

  idiff = kdiff * (b0 + b1 + b2);
  gl_Position = mc * pv;
}
