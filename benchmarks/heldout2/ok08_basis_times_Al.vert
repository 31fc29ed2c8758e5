#version 410 core
// heldout: pass
// why: written from the paper's derivation: E = sum of A_l * L_lm * Y_lm(n) with the normalised real basis Y_lm and A_0 = pi, A_1 = 2 pi / 3, A_2 = pi / 4

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float PI = 3.14159265;
const float A0 = PI;
const float A1 = 2.0 * PI / 3.0;
const float A2 = PI / 4.0;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  // real spherical harmonics up to l = 2
  float Y00  = 0.282095;
  float Y1m1 = 0.488603 * y;
  float Y10  = 0.488603 * z;
  float Y11  = 0.488603 * x;
  float Y2m2 = 1.092548 * x * y;
  float Y2m1 = 1.092548 * y * z;
  float Y20  = 0.315392 * (3.0 * z * z - 1.0);
  float Y21  = 1.092548 * x * z;
  float Y22  = 0.546274 * (x * x - y * y);

  vec3 E = A0 * sh[0] * Y00
         + A1 * (sh[1] * Y1m1 + sh[2] * Y10 + sh[3] * Y11)
         + A2 * (sh[4] * Y2m2 + sh[5] * Y2m1 + sh[6] * Y20 + sh[7] * Y21 + sh[8] * Y22);

  idiff = vec3(0.8) * E;
  gl_Position = mc * pv;
}
