// expect: term_mismatch @ #define C1 0.511664
#version 410 core
// k1..k5 as macros; C1 was typed with k2's value
#define C1 0.511664
#define C2 0.511664
#define C3 0.743125
#define C4 0.886227
#define C5 0.247708
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = C4 * sh[0] - C5 * sh[6] + C3 * sh[6] * n.z * n.z;
  e += 2.0 * C2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  e += 2.0 * 0.429043 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);
  e += C1 * sh[8] * (n.x * n.x - n.y * n.y);
  idiff = vec3(0.8) * e;
  gl_Position = mc * pv;
}
