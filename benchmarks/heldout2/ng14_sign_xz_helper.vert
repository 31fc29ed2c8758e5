#version 410 core
// heldout: fail term_mismatch
// line: return a * (sh[4] * n.x * n.y - sh[7] * n.x * n.z + sh[5] * n.y * n.z);
// why: the L21 xz term's sign is wrong in the cross-term helper

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

vec3 crossTerms(vec3 n, float a)
{
  return a * (sh[4] * n.x * n.y - sh[7] * n.x * n.z + sh[5] * n.y * n.z);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 E = 0.429043 * sh[8] * (n.x * n.x - n.y * n.y) + 0.743125 * sh[6] * n.z * n.z
         + 0.886227 * sh[0] - 0.247708 * sh[6]
         + crossTerms(n, 2.0 * 0.429043)
         + 2.0 * 0.511664 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  idiff = vec3(0.8) * E;
  gl_Position = mc * pv;
}
