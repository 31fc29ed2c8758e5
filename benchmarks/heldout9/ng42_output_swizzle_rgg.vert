#version 410 core
// heldout: fail channel_mismatch
// line: idiff = kdiff * e.rgg;
// why: swizzle typo e.rgg for e.rgb: blue shows the green channel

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
  vec3 e = k1 * sh[8] * (n.x * n.x - n.y * n.y) + k3 * sh[6] * n.z * n.z + k4 * sh[0] - k5 * sh[6]
         + 2.0 * k1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
         + 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  idiff = kdiff * e.rgg;
  gl_Position = mc * pv;
}
