// expect: term_mismatch @ #define K1 0.43 || #define K2 0.51 || #define K3 0.74 || #define K4 0.89 || #define K5 0.25
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
#define K1 0.43
#define K2 0.51
#define K3 0.74
#define K4 0.89
#define K5 0.25
void main()
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = K4 * sh[0] + 2.0 * K2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z)
         + 2.0 * K1 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z)
         + K3 * sh[6] * n.z * n.z - K5 * sh[6] + K1 * sh[8] * (n.x * n.x - n.y * n.y);
  idiff = vec3(0.8) * e;
  gl_Position = mc * pv;
}
