#version 410 core
// heldout: fail channel_mismatch
// line: int ch = 2 - c;
// why: the helper reads coefficient channel 2 - c for output channel c, so red and blue are exchanged
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

float irr(int c, vec3 n)
{
  int ch = 2 - c;
  return 0.429043 * sh[8][ch] * (n.x * n.x - n.y * n.y)
       + 0.743125 * sh[6][ch] * n.z * n.z
       + 0.886227 * sh[0][ch]
       - 0.247708 * sh[6][ch]
       + 0.858086 * (sh[4][ch] * n.x * n.y + sh[7][ch] * n.x * n.z + sh[5][ch] * n.y * n.z)
       + 1.023328 * (sh[3][ch] * n.x + sh[1][ch] * n.y + sh[2][ch] * n.z);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = vec3(0.0);
  for (int c = 0; c < 3; c++)
  {
    e[c] = irr(c, n);
  }
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
