#version 410 core
// heldout: fail term_mismatch
// line: case 7: b = n.x * n.y; break;
// why: case 7 (L21, x z) was copied from case 4 and still returns x y

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

float polyOf(int i, vec3 n)
{
  float b = 0.0;
  switch (i)
  {
    case 0: b = 0.886227; break;
    case 1: b = 1.023328 * n.y; break;
    case 2: b = 1.023328 * n.z; break;
    case 3: b = 1.023328 * n.x; break;
    case 4: b = n.x * n.y; break;
    case 5: b = n.y * n.z; break;
    case 6: b = 0.743125 * n.z * n.z - 0.247708; break;
    case 7: b = n.x * n.y; break;
    case 8: b = 0.429043 * (n.x * n.x - n.y * n.y); break;
  }
  if (i == 4 || i == 5 || i == 7) b *= 0.858086;
  return b;
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 E = vec3(0.0);
  for (int i = 0; i < 9; i++) E += polyOf(i, n) * sh[i];
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
