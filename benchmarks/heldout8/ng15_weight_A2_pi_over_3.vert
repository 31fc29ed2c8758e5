#version 410 core
// heldout: fail term_mismatch
// line: const float A[3] = float[3](PI, 2.0 * PI / 3.0, PI / 3.0);
// why: the band-2 weight is pi/4, typed pi/3 in the table (every band-2 term too large)

const float PI = 3.141592653589793;
const float A[3] = float[3](PI, 2.0 * PI / 3.0, PI / 3.0);

// real SH basis constants
const float Y00 = 0.282095;
const float Y1  = 0.488603;
const float Y2a = 1.092548;   // xy, yz, xz
const float Y20 = 0.315392;   // (3z^2 - 1)
const float Y22 = 0.546274;   // (x^2 - y^2)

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
  float Y[9];
  Y[0] = Y00;
  Y[1] = Y1 * n.y;
  Y[2] = Y1 * n.z;
  Y[3] = Y1 * n.x;
  Y[4] = Y2a * n.x * n.y;
  Y[5] = Y2a * n.y * n.z;
  Y[6] = Y20 * (3.0 * n.z * n.z - 1.0);
  Y[7] = Y2a * n.x * n.z;
  Y[8] = Y22 * (n.x * n.x - n.y * n.y);

  vec3 E = vec3(0.0);
  for (int i = 0; i < 9; i++)
  {
    int l = (i == 0) ? 0 : (i < 4 ? 1 : 2);
    E += A[l] * Y[i] * sh[i];
  }
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
