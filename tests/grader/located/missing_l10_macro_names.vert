// expect: term_mismatch @ vec3 linear = 2.0 * K2
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
#define L00 sh[0]
#define L1m1 sh[1]
#define L10 sh[2]
#define L11 sh[3]
#define L2m2 sh[4]
#define L2m1 sh[5]
#define L20 sh[6]
#define L21 sh[7]
#define L22 sh[8]
const float K1 = 0.429043, K2 = 0.511664, K3 = 0.743125, K4 = 0.886227, K5 = 0.247708;
void main()
{
  vec3 n = normalize((mg * nv).xyz);
  float nx = n.x, ny = n.y, nz = n.z;
  vec3 constant = K4 * L00 - K5 * L20;
  vec3 linear = 2.0 * K2 * (L11 * nx + L1m1 * ny);
  vec3 quad = K1 * L22 * (nx * nx - ny * ny) + K3 * L20 * nz * nz
            + 2.0 * K1 * (L2m2 * nx * ny + L21 * nx * nz + L2m1 * ny * nz);
  idiff = vec3(0.8) * (constant + linear + quad);
  gl_Position = mc * pv;
}
