#version 410 core
// heldout: fail compile_error
// line: uniform mat4 mw;
// debatable: the semicolon is missing after the struct's closing brace on the line before (`} // Coefficients`); the compiler complains at the next declaration
// why: a struct definition closed with } and no semicolon, so the next declaration is a syntax error.

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

struct Coefficients
{
  vec3 L00, L1m1, L10, L11, L2m2, L2m1, L20, L21, L22;
} // Coefficients
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

Coefficients fetch()
{
  return Coefficients(sh[0], sh[1], sh[2], sh[3], sh[4], sh[5], sh[6], sh[7], sh[8]);
}

void main(void)
{
  const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
  Coefficients c = fetch();
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = k1 * c.L22 * (n.x * n.x - n.y * n.y) + k3 * c.L20 * n.z * n.z + k4 * c.L00 - k5 * c.L20
         + 2.0 * k1 * (c.L2m2 * n.x * n.y + c.L21 * n.x * n.z + c.L2m1 * n.y * n.z)
         + 2.0 * k2 * (c.L11 * n.x + c.L1m1 * n.y + c.L10 * n.z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
