// expect: term_mismatch @ #define L2_1 sh[7]
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
#define L00  sh[0]
#define L1_1 sh[1]
#define L10  sh[2]
#define L11  sh[3]
#define L2_2 sh[4]
#define L2_1 sh[7]
#define L20  sh[6]
#define L21  sh[7]
#define L22  sh[8]
const vec3 kdiff = vec3(0.8);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 e = 0.886227 * L00 - 0.247708 * L20;
  e += 1.023328 * (L1_1 * y + L10 * z + L11 * x);
  e += 0.858086 * (L2_2 * x * y + L2_1 * y * z + L21 * x * z);
  e += 0.743125 * L20 * z * z + 0.429043 * L22 * (x * x - y * y);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
