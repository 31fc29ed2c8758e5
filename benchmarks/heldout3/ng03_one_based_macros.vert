#version 410 core
// heldout: fail term_mismatch
// line: #define L
// debatable: uses_sh9 (L22 is read from sh[9]) is defensible, but every coefficient is one index too far, and the fix is the nine macros
// why: the student named the coefficients by macros and numbered them from 1, so each reads the next one: L00 = sh[1], ..., L22 = sh[9].

#define L00  sh[1]
#define L1m1 sh[2]
#define L10  sh[3]
#define L11  sh[4]
#define L2m2 sh[5]
#define L2m1 sh[6]
#define L20  sh[7]
#define L21  sh[8]
#define L22  sh[9]

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

void main(void)
{
  const float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 E = c1 * L22 * (x * x - y * y) + c3 * L20 * z * z + c4 * L00 - c5 * L20
         + 2.0 * c1 * (L2m2 * x * y + L21 * x * z + L2m1 * y * z)
         + 2.0 * c2 * (L11 * x + L1m1 * y + L10 * z);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
