#version 410 core
// heldout: pass
// why: constants derived from pi as A_l times the basis normalisation, in another algebraic grouping (k1 = A2 * Y22 norm / 2 etc.); differs from the rounded k1..k5 by about 1e-6.

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float PI = 3.14159265358979;

// clamped-cosine convolution A_l
const float A0 = PI;
const float A1 = 2.0 * PI / 3.0;
const float A2 = PI / 4.0;

// normalisation of the real spherical harmonics
const float Y00 = 0.5 * sqrt(1.0 / PI);
const float Y1  = sqrt(3.0 / (4.0 * PI));
const float Y2a = 0.5 * sqrt(15.0 / PI);   // xy, yz, xz
const float Y20 = 0.25 * sqrt(5.0 / PI);   // (3z^2 - 1)
const float Y22 = 0.25 * sqrt(15.0 / PI);  // (x^2 - y^2)

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  vec3 band0 = A0 * Y00 * sh[0];
  vec3 band1 = A1 * Y1 * (sh[1] * y + sh[2] * z + sh[3] * x);
  vec3 band2 = A2 * (Y2a * (sh[4] * x * y + sh[5] * y * z + sh[7] * x * z)
                   + Y20 * sh[6] * (3.0 * z * z - 1.0)
                   + Y22 * sh[8] * (x * x - y * y));

  idiff = kdiff * (band0 + band1 + band2);
  gl_Position = mc * pv;
}
