#version 410 core
// heldout: fail term_mismatch
// line: for (int l = 0; l < 2; l++)
// why: the loop over bands stops after band 1 (l < 2 instead of l <= 2): band 2 lost

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float PI = 3.14159265;

float Ylm(int l, int m, vec3 n)
{
  if (l == 0) return 0.282095;
  if (l == 1)
  {
    if (m == -1) return 0.488603 * n.y;
    if (m == 0) return 0.488603 * n.z;
    return 0.488603 * n.x;
  }
  if (m == -2) return 1.092548 * n.x * n.y;
  if (m == -1) return 1.092548 * n.y * n.z;
  if (m == 0) return 0.315392 * (3.0 * n.z * n.z - 1.0);
  if (m == 1) return 1.092548 * n.x * n.z;
  return 0.546274 * (n.x * n.x - n.y * n.y);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float Al[3] = float[3](PI, 2.0 * PI / 3.0, PI / 4.0);
  vec3 E = vec3(0.0);
  for (int l = 0; l < 2; l++)
  {
    for (int m = -l; m <= l; m++)
    {
      E += Al[l] * Ylm(l, m, n) * sh[l * l + l + m];
    }
  }
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
