// expect: extra_term @ c1 * L22 * n.x * n.x - n.y * n.y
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
vec3 band2(vec3 n)
{
  float c1 = 0.429043, c3 = 0.743125, c5 = 0.247708;
  return c1 * L22 * n.x * n.x - n.y * n.y + c3 * L20 * n.z * n.z - c5 * L20
       + 2.0 * c1 * (L2m2 * n.x * n.y + L21 * n.x * n.z + L2m1 * n.y * n.z);
}
void main()
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = 0.886227 * L00 + 1.023328 * (L11 * n.x + L1m1 * n.y + L10 * n.z) + band2(n);
  idiff = vec3(0.8) * e;
  gl_Position = mc * pv;
}
