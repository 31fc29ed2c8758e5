// expect: term_mismatch @ 0.858086, 0.858086, 0.743125, 0.858086, 0.743125);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8);

// weight of sh[i] in the slide's formula, in the order of sh[]
const float WEIGHT[9] = float[9](0.886227, 1.023328, 1.023328, 1.023328,
                                 0.858086, 0.858086, 0.743125, 0.858086, 0.743125);

float basis(int i, vec3 n)
{
  if (i == 0) return 1.0;
  if (i == 1) return n.y;
  if (i == 2) return n.z;
  if (i == 3) return n.x;
  if (i == 4) return n.x * n.y;
  if (i == 5) return n.y * n.z;
  if (i == 6) return n.z * n.z;
  if (i == 7) return n.x * n.z;
  return n.x * n.x - n.y * n.y;
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = -0.247708 * sh[6];
  for (int i = 0; i < 9; i++)
    e += WEIGHT[i] * basis(i, n) * sh[i];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
