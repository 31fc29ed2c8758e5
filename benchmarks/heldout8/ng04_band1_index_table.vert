#version 410 core
// heldout: fail term_mismatch
// line: const int lin[3] = int[3](3, 2, 1);
// why: the table of which sh[] goes with x, y, z has L10 on y and L1-1 on z (should be 3, 1, 2)

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

// sh index of the coefficient for n.x, n.y, n.z
const int lin[3] = int[3](3, 2, 1);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);

  vec3 E = 0.886227 * sh[0] - 0.247708 * sh[6];
  for (int a = 0; a < 3; a++)
    E += 1.023328 * sh[lin[a]] * n[a];

  E += 0.858086 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z);
  E += 0.743125 * sh[6] * n.z * n.z;
  E += 0.429043 * sh[8] * (n.x * n.x - n.y * n.y);

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
