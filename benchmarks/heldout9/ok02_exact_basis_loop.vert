#version 410 core
// heldout: pass
// why: real SH basis Y_lm with exact constants from pi, times band weights A_l, summed over arrays
#define PI 3.14159265358979

const vec3 kdiff = vec3(0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);

  // real spherical harmonics (no Condon-Shortley phase, as in the paper)
  float c0 = 0.5 * sqrt(1.0 / PI);
  float c1 = sqrt(3.0 / (4.0 * PI));
  float c2 = 0.5 * sqrt(15.0 / PI);
  float c3 = 0.25 * sqrt(5.0 / PI);
  float c4 = 0.25 * sqrt(15.0 / PI);

  float Y[9];
  Y[0] = c0;
  Y[1] = c1 * n.y;
  Y[2] = c1 * n.z;
  Y[3] = c1 * n.x;
  Y[4] = c2 * n.x * n.y;
  Y[5] = c2 * n.y * n.z;
  Y[6] = c3 * (3.0 * n.z * n.z - 1.0);
  Y[7] = c2 * n.x * n.z;
  Y[8] = c4 * (n.x * n.x - n.y * n.y);

  // convolution with the clamped cosine
  float A[9] = float[9](PI,
                        2.0 * PI / 3.0, 2.0 * PI / 3.0, 2.0 * PI / 3.0,
                        PI / 4.0, PI / 4.0, PI / 4.0, PI / 4.0, PI / 4.0);

  vec3 E = vec3(0.0);
  for (int i = 0; i < 9; ++i)
    E += A[i] * Y[i] * sh[i];

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
