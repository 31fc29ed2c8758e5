#version 410 core
// heldout: fail term_mismatch
// line: const float Y20c = 1 / 4 * sqrt(5.0 / PI);
// why: 1 / 4 is an integer division (0), so Y20's constant and the whole L20 term vanish

const float PI = 3.14159265358979;

// SH basis normalisation constants
const float Y00c = 0.5 * sqrt(1.0 / PI);
const float Y1c  = sqrt(3.0 / (4.0 * PI));
const float Y2c  = 0.5 * sqrt(15.0 / PI);
const float Y20c = 1 / 4 * sqrt(5.0 / PI);
const float Y22c = 0.25 * sqrt(15.0 / PI);

// convolution with the clamped cosine
const float A0 = PI;
const float A1 = 2.0 * PI / 3.0;
const float A2 = PI / 4.0;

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
  vec3 E = A0 * Y00c * sh[0]
         + A1 * Y1c * (sh[1] * n.y + sh[2] * n.z + sh[3] * n.x)
         + A2 * Y2c * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z)
         + A2 * Y20c * (3.0 * n.z * n.z - 1.0) * sh[6]
         + A2 * Y22c * (n.x * n.x - n.y * n.y) * sh[8];
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
