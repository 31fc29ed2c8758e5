#version 410 core
// heldout: fail extra_term
// line: idiff = vec3(0.8, 0.8, 0.8) + irradiance(normal);
// debatable: scale (kdiff missing) and extra_term (a constant 0.8 added) are both true; extra_term names the +
// why: kdiff added instead of multiplied

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

#define L00  sh[0]
#define L1m1 sh[1]
#define L10  sh[2]
#define L11  sh[3]
#define L2m2 sh[4]
#define L2m1 sh[5]
#define L20  sh[6]
#define L21  sh[7]
#define L22  sh[8]

vec3 irradiance(vec3 n)
{
  float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;
  vec3 band0 = c4 * L00 - c5 * L20;
  vec3 band1 = 2.0 * c2 * (L11 * n.x + L1m1 * n.y + L10 * n.z);
  vec3 band2 = c1 * L22 * (n.x * n.x - n.y * n.y) + c3 * L20 * n.z * n.z;
  vec3 cross = 2.0 * c1 * (L2m2 * n.x * n.y + L21 * n.x * n.z + L2m1 * n.y * n.z);
  return band0 + band1 + band2 + cross;
}

void main()
{
  vec3 normal = normalize((mg * nv).xyz);
  idiff = vec3(0.8, 0.8, 0.8) + irradiance(normal);
  gl_Position = mc * pv;
}
