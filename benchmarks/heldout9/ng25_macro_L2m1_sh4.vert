#version 410 core
// heldout: fail term_mismatch
// line: #define L2m1 sh[4]
// why: coefficient names as macros; L2m1 defined as sh[4] (copied from the L2m2 line, index not changed)

#define L00  sh[0]
#define L1m1 sh[1]
#define L10  sh[2]
#define L11  sh[3]
#define L2m2 sh[4]
#define L2m1 sh[4]
#define L20  sh[6]
#define L21  sh[7]
#define L22  sh[8]

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  const float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;
  vec3 E = c1 * L22 * (x * x - y * y) + c3 * L20 * z * z + c4 * L00 - c5 * L20
         + 2.0 * c1 * (L2m2 * x * y + L21 * x * z + L2m1 * y * z)
         + 2.0 * c2 * (L11 * x + L1m1 * y + L10 * z);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
