#version 410 core
// heldout: pass
// why: the L20 term written as k5 * (3 z^2 - 1) (k3 = 3 k5 to about 1e-6)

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
  const float K1 = 0.429043, K2 = 0.511664, K4 = 0.886227, K5 = 0.247708;
  vec3 N = normalize((mg * nv).xyz);

  vec3 irr = K4 * sh[0]
           + K5 * sh[6] * (3.0 * N.z * N.z - 1.0)
           + K1 * sh[8] * (N.x * N.x - N.y * N.y)
           + 2.0 * K1 * (sh[4] * N.x * N.y + sh[5] * N.y * N.z + sh[7] * N.z * N.x)
           + 2.0 * K2 * (sh[1] * N.y + sh[2] * N.z + sh[3] * N.x);

  idiff = kdiff * irr;
  gl_Position = mc * pv;
}
