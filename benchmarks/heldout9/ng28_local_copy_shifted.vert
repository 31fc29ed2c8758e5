#version 410 core
// heldout: fail term_mismatch
// line: L[i] = sh[i + 1];
// why: a local copy of the coefficients "skipping" an imagined header entry: every L_k read from sh[k+1]

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  vec3 L[9];
  for (int i = 0; i < 9; i++)
    L[i] = sh[i + 1];

  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 E = 0.429043 * L[8] * (x * x - y * y) + 0.743125 * L[6] * z * z + 0.886227 * L[0] - 0.247708 * L[6]
         + 0.858086 * (L[4] * x * y + L[7] * x * z + L[5] * y * z)
         + 1.023328 * (L[3] * x + L[1] * y + L[2] * z);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
