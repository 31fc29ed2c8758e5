#version 410 core
// heldout: fail loop_limit
// line: for (int m = -l; m <= l; m--)
// why: the inner loop counts m down from -l, so m <= l never fails

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

float basis(int k, vec3 n)
{
  if (k == 0) return 1.0;
  if (k == 1) return n.y;
  if (k == 2) return n.z;
  if (k == 3) return n.x;
  if (k == 4) return n.x * n.y;
  if (k == 5) return n.y * n.z;
  if (k == 6) return n.z * n.z;
  if (k == 7) return n.x * n.z;
  return n.x * n.x - n.y * n.y;
}

const float W[9] = float[9](0.886227, 1.023328, 1.023328, 1.023328,
                            0.858086, 0.858086, 0.743125, 0.858086, 0.429043);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 E = -0.247708 * sh[6];
  for (int l = 0; l <= 2; l++)
  {
    for (int m = -l; m <= l; m--)
    {
      int k = l * l + l + m;
      E += W[k] * basis(k, n) * sh[k];
    }
  }
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
