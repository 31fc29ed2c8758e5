// expect: term_mismatch @ #define A2 (1 / 4 * PI)
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
#define PI 3.14159265
#define A2 (1 / 4 * PI)

void main(void)
{
  vec3 d = normalize((mg * nv).xyz);
  vec3 e = 0.886227 * sh[0] + 1.023328 * (sh[1] * d.y + sh[2] * d.z + sh[3] * d.x);
  e += A2 * 1.092548 * (sh[4] * d.x * d.y + sh[5] * d.y * d.z + sh[7] * d.x * d.z);
  e += A2 * 0.315392 * sh[6] * (3.0 * d.z * d.z - 1.0);
  e += A2 * 0.546274 * sh[8] * (d.x * d.x - d.y * d.y);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
