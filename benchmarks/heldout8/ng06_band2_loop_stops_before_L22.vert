#version 410 core
// heldout: fail term_mismatch
// line: for (int m = -2; m < 2; m++)
// why: the loop over m in band 2 stops at m = 1, so L22 (m = 2) is never added

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

// band 2 polynomial for m = -2..2 (x y, y z, z^2, x z, x^2 - y^2)
float P2(int m, vec3 n)
{
  if (m == -2) return 2.0 * 0.429043 * n.x * n.y;
  if (m == -1) return 2.0 * 0.429043 * n.y * n.z;
  if (m == 0)  return 0.743125 * n.z * n.z - 0.247708;
  if (m == 1)  return 2.0 * 0.429043 * n.x * n.z;
  return 0.429043 * (n.x * n.x - n.y * n.y);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);

  vec3 irr = 0.886227 * sh[0];
  irr += 2.0 * 0.511664 * (sh[1] * n.y + sh[2] * n.z + sh[3] * n.x);
  for (int m = -2; m < 2; m++)
  {
    irr += P2(m, n) * sh[6 + m];
  }

  idiff = kdiff * irr;
  gl_Position = mc * pv;
}
