#version 410 core
// heldout: fail term_mismatch
// line: sh[i] * n[i - 1]
// why: sh[1], sh[2], sh[3] taken as the x, y, z coefficients; the assignment's order is L1-1 (y), L10 (z), L11 (x)

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

void main(void)
{
  // 法線 (視点座標系)
  vec3 n = normalize((mg * nv).xyz);

  // l = 0
  vec3 e = 0.886227 * sh[0];

  // l = 1 : sh[1..3]
  for (int i = 1; i <= 3; i++)
  {
    e += 2.0 * 0.511664 * sh[i] * n[i - 1];
  }

  // l = 2
  e += 0.429043 * sh[8] * (n.x * n.x - n.y * n.y) + 0.743125 * sh[6] * n.z * n.z - 0.247708 * sh[6];
  e += 2.0 * 0.429043 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);

  idiff = vec3(0.8) * e;
  gl_Position = mc * pv;
}
