// expect: term_mismatch @ #define W_L20 (0.743125 / 2.0)
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8);

#define W_L22 0.429043
#define W_L20 (0.743125 / 2.0)
#define W_L00 0.886227
#define W_C20 0.247708
#define W_B1 1.023328
#define W_X2 0.858086

void main(void)
{
  vec3 N = normalize((mg * nv).xyz);
  vec3 sum = W_L00 * sh[0];
  sum += W_B1 * (sh[1] * N.y + sh[2] * N.z + sh[3] * N.x);
  sum += W_X2 * (sh[4] * N.x * N.y + sh[5] * N.y * N.z + sh[7] * N.x * N.z);
  sum += W_L20 * sh[6] * N.z * N.z - W_C20 * sh[6];
  sum += W_L22 * sh[8] * (N.x * N.x - N.y * N.y);
  idiff = kdiff * sum;
  gl_Position = mc * pv;
}
