#version 410 core
// heldout: fail term_mismatch
// line: + 2.0 * c2 * L11 * x + L1m1 * y + L10 * z
// debatable: the weights are missing on two terms rather than a polynomial left outside its product, so term_mismatch, not extra_term (precedence)
// why: the brackets after 2 c2 left out: only the L11 term gets its weight, L1-1 and L10 are added bare
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;

void main(void)
{
  vec3 L00 = sh[0], L1m1 = sh[1], L10 = sh[2], L11 = sh[3];
  vec3 L2m2 = sh[4], L2m1 = sh[5], L20 = sh[6], L21 = sh[7], L22 = sh[8];
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  vec3 E = c1 * L22 * (x * x - y * y) + c3 * L20 * z * z + c4 * L00 - c5 * L20
         + 2.0 * c1 * (L2m2 * x * y + L21 * x * z + L2m1 * y * z)
         + 2.0 * c2 * L11 * x + L1m1 * y + L10 * z;

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
