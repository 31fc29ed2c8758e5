#version 410 core
// heldout: fail term_mismatch
// line: vec3 e1 = band1(n, sh[1], sh[2], sh[3]);
// why: the helper takes the x, y, z coefficients (L11, L1-1, L10); the call passes them in sh order

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

// linear band: coefficients for x, y and z
vec3 band1(vec3 n, vec3 Lx, vec3 Ly, vec3 Lz)
{
  return 2.0 * 0.511664 * (Lx * n.x + Ly * n.y + Lz * n.z);
}

vec3 band2(vec3 n)
{
  return 0.429043 * sh[8] * (n.x * n.x - n.y * n.y)
       + 0.743125 * sh[6] * n.z * n.z - 0.247708 * sh[6]
       + 2.0 * 0.429043 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e0 = 0.886227 * sh[0];
  vec3 e1 = band1(n, sh[1], sh[2], sh[3]);
  vec3 e2 = band2(n);
  idiff = kdiff * (e0 + e1 + e2);
  gl_Position = mc * pv;
}
