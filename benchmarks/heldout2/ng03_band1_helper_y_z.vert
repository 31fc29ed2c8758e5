#version 410 core
// heldout: fail term_mismatch
// line: return sh[3] * n.x + sh[1] * n.z + sh[2] * n.y
// why: in the helper L1-1 is paired with z and L10 with y

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

vec3 linearPart(vec3 n)
{
  return sh[3] * n.x + sh[1] * n.z + sh[2] * n.y;
}

vec3 quadraticPart(vec3 n)
{
  return 0.429043 * sh[8] * (n.x * n.x - n.y * n.y)
       + 0.743125 * sh[6] * n.z * n.z
       + 0.858086 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 E = 0.886227 * sh[0] - 0.247708 * sh[6] + 1.023328 * linearPart(n) + quadraticPart(n);
  idiff = vec3(0.8, 0.8, 0.8) * E;
  gl_Position = mc * pv;
}
