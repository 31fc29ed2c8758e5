#version 410 core
// heldout: fail term_mismatch
// line: Y[1] = -0.488603 * n.y;
// why: basis copied from a physics table with the Condon-Shortley phase; the paper's coefficients use none, so L1-1 flips sign

const float PI = 3.14159265;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float Y[9];
  Y[0] = 0.282095;
  Y[1] = -0.488603 * n.y;
  Y[2] = 0.488603 * n.z;
  Y[3] = 0.488603 * n.x;
  Y[4] = 1.092548 * n.x * n.y;
  Y[5] = 1.092548 * n.y * n.z;
  Y[6] = 0.315392 * (3.0 * n.z * n.z - 1.0);
  Y[7] = 1.092548 * n.x * n.z;
  Y[8] = 0.546274 * (n.x * n.x - n.y * n.y);

  vec3 E = vec3(0.0);
  for (int i = 0; i < 9; i++)
  {
    float A = (i == 0) ? PI : ((i < 4) ? 2.0 * PI / 3.0 : PI / 4.0);
    E += A * Y[i] * sh[i];
  }
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
