// expect: term_mismatch @ const int at[9] = int[9](1, 2, 3, 4, 5, 6, 7, 8, 9);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8);
const int at[9] = int[9](1, 2, 3, 4, 5, 6, 7, 8, 9);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 a = sh[at[0]];
  vec3 b1 = sh[at[1]], b2 = sh[at[2]], b3 = sh[at[3]];
  vec3 c4 = sh[at[4]], c5 = sh[at[5]], c6 = sh[at[6]], c7 = sh[at[7]], c8 = sh[at[8]];
  vec3 e = 0.886227 * a - 0.247708 * c6 + 1.023328 * (b3 * n.x + b1 * n.y + b2 * n.z)
         + 0.858086 * (c4 * n.x * n.y + c7 * n.x * n.z + c5 * n.y * n.z)
         + 0.743125 * c6 * n.z * n.z + 0.429043 * c8 * (n.x * n.x - n.y * n.y);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
