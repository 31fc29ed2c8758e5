#version 410 core
// heldout: fail term_mismatch
// line: const float A1 = 2 / 3 * PI;
// why: the paper's form A_l L_lm Y_lm, but 2 / 3 is an integer division: A1 = 0 and the whole l = 1 band is lost

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float PI = 3.14159265;
const float A0 = PI;
const float A1 = 2 / 3 * PI;
const float A2 = PI / 4.0;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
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

  vec3 E = A0 * Y[0] * sh[0];
  for (int m = 1; m <= 3; m++) E += A1 * Y[m] * sh[m];
  for (int m = 4; m <= 8; m++) E += A2 * Y[m] * sh[m];

  idiff = vec3(0.8) * E;
  gl_Position = mc * pv;
}
