// expect: uses_sh9 @ #define COEF_22 sh[9]
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

#define COEF_22 sh[9]
#define A 0.429043
#define B 0.511664

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 band2 = A * COEF_22 * (n.x * n.x - n.y * n.y) + 0.743125 * sh[6] * n.z * n.z - 0.247708 * sh[6]
             + 2.0 * A * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);
  vec3 band1 = 2.0 * B * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  idiff = vec3(0.8) * (0.886227 * sh[0] + band1 + band2);
  gl_Position = mc * pv;
}
