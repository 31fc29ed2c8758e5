// expect: term_mismatch @ float L2m2 = sh[5][ch];
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e;
  for (int ch = 0; ch < 3; ++ch)
  {
    float L00 = sh[0][ch];
    float L2m2 = sh[5][ch];
    float L2m1 = sh[5][ch];
    e[ch] = 0.886227 * L00 + 0.858086 * (L2m2 * n.x * n.y + sh[7][ch] * n.x * n.z + L2m1 * n.y * n.z)
          + 0.429043 * sh[8][ch] * (n.x * n.x - n.y * n.y) + 0.743125 * sh[6][ch] * n.z * n.z
          - 0.247708 * sh[6][ch] + 1.023328 * (sh[3][ch] * n.x + sh[1][ch] * n.y + sh[2][ch] * n.z);
  }
  idiff = vec3(0.8) * e;
  gl_Position = mc * pv;
}
