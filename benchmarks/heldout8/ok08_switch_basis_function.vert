#version 410 core
// heldout: pass
// why: basis value by index through a switch with a default, weights from a second switch

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

float basisValue(int i, vec3 n)
{
  switch (i)
  {
    case 0: return 1.0;
    case 1: return n.y;
    case 2: return n.z;
    case 3: return n.x;
    case 4: return n.x * n.y;
    case 5: return n.y * n.z;
    case 6: return n.z * n.z;
    case 7: return n.x * n.z;
    default: return n.x * n.x - n.y * n.y;
  }
}

float weightOf(int i)
{
  if (i == 0) return 0.886227;
  if (i < 4) return 2.0 * 0.511664;
  if (i == 6) return 0.743125;
  if (i == 8) return 0.429043;
  return 2.0 * 0.429043;
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 sum = -0.247708 * sh[6];
  for (int i = 0; i < 9; i++)
    sum += weightOf(i) * basisValue(i, n) * sh[i];
  idiff = kdiff * sum;
  gl_Position = mc * pv;
}
