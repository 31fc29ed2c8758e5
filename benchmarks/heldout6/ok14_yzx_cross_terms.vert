#version 410 core
// heldout: pass
// why: a correct answer: squares from n * n and cross terms from n * n.yzx (xy, yz, zx), coefficients through a function-like macro
//
// ggsample10: short macros for the coefficients, cross terms from n * n.yzx
//

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

#define L(i) sh[i]

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 sq = n * n;          // x^2, y^2, z^2
  vec3 cr = n * n.yzx;      // xy, yz, zx
  vec3 e = k4 * L(0) - k5 * L(6)
         + 2.0 * k2 * (L(3) * n.x + L(1) * n.y + L(2) * n.z)
         + k1 * L(8) * (sq.x - sq.y) + k3 * L(6) * sq.z
         + 2.0 * k1 * (L(4) * cr.x + L(5) * cr.y + L(7) * cr.z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
