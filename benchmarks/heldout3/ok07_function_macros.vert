#version 410 core
// heldout: pass
// why: function-like macros for the coefficient names and the squares, every argument parenthesised.

#define L(l, m)  sh[(l) * (l) + (l) + (m)]
#define SQ(a)    ((a) * (a))
#define K1 0.429043
#define K2 0.511664
#define K3 0.743125
#define K4 0.886227
#define K5 0.247708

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
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 e = K1 * L(2, 2) * (SQ(x) - SQ(y)) + K3 * L(2, 0) * SQ(z) + K4 * L(0, 0) - K5 * L(2, 0)
         + 2.0 * K1 * (L(2, -2) * x * y + L(2, 1) * x * z + L(2, -1) * y * z)
         + 2.0 * K2 * (L(1, 1) * x + L(1, -1) * y + L(1, 0) * z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
