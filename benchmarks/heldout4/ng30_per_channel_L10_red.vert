#version 410 core
// heldout: fail channel_mismatch
// line: float L10 = sh[2].r;
// why: a per-channel loop of scalars where one coefficient is read as .r instead of [c]: green and blue take red's L10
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

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  for (int c = 0; c < 3; ++c)
  {
    float L00 = sh[0][c];
    float L1m1 = sh[1][c];
    float L10 = sh[2].r;
    float L11 = sh[3][c];
    float L2m2 = sh[4][c];
    float L2m1 = sh[5][c];
    float L20 = sh[6][c];
    float L21 = sh[7][c];
    float L22 = sh[8][c];
    float E = k1 * L22 * (x * x - y * y) + k3 * L20 * z * z + k4 * L00 - k5 * L20
            + 2.0 * k1 * (L2m2 * x * y + L21 * x * z + L2m1 * y * z)
            + 2.0 * k2 * (L11 * x + L1m1 * y + L10 * z);
    idiff[c] = kdiff[c] * E;
  }
  gl_Position = mc * pv;
}
