#version 410 core
// heldout: pass
// why: the output reassigned in every pass of a loop with literal bounds (it surely runs, the last pass has the full sum)

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

float basisWeight(int i, vec3 n)
{
  if (i == 0) return 0.886227;
  if (i == 1) return 1.023328 * n.y;
  if (i == 2) return 1.023328 * n.z;
  if (i == 3) return 1.023328 * n.x;
  if (i == 4) return 0.858086 * n.x * n.y;
  if (i == 5) return 0.858086 * n.y * n.z;
  if (i == 6) return 0.743125 * n.z * n.z - 0.247708;
  if (i == 7) return 0.858086 * n.x * n.z;
  return 0.429043 * (n.x * n.x - n.y * n.y);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 total = vec3(0.0);
  for (int i = 0; i < 9; i++)
  {
    total += basisWeight(i, n) * sh[i];
    idiff = vec3(0.8) * total;
  }
  gl_Position = mc * pv;
}
