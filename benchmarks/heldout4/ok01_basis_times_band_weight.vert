#version 410 core
// heldout: pass
// why: the generic form E = sum A_l L_lm Y_lm(n): normalised real SH basis (0.282095 ...) times the band weights pi, 2pi/3, pi/4, in one loop
//
// ggsample10: irradiance from spherical harmonics

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float PI = 3.14159265;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);

  // real spherical harmonics up to l = 2
  float Y[9];
  Y[0] = 0.282095;
  Y[1] = 0.488603 * n.y;
  Y[2] = 0.488603 * n.z;
  Y[3] = 0.488603 * n.x;
  Y[4] = 1.092548 * n.x * n.y;
  Y[5] = 1.092548 * n.y * n.z;
  Y[6] = 0.315392 * (3.0 * n.z * n.z - 1.0);
  Y[7] = 1.092548 * n.x * n.z;
  Y[8] = 0.546274 * (n.x * n.x - n.y * n.y);

  // convolution with the clamped cosine: A0 = pi, A1 = 2pi/3, A2 = pi/4
  float A[9] = float[](PI, 2.0 * PI / 3.0, 2.0 * PI / 3.0, 2.0 * PI / 3.0,
                       PI / 4.0, PI / 4.0, PI / 4.0, PI / 4.0, PI / 4.0);

  vec3 E = vec3(0.0);
  for (int i = 0; i < 9; i++)
  {
    E += A[i] * Y[i] * sh[i];
  }

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
