#version 410 core
// heldout: fail term_mismatch
// line: const float K2 = (2.0 * PI / 3.0) * sqrt(3.0 / (4.0 * PI));
// why: (2 pi / 3) sqrt(3 / (4 pi)) is 2 k2, not k2; the formula then doubles it again

const float PI = 3.14159265;

const float K1 = (PI / 4.0) * 0.25 * sqrt(15.0 / PI);
const float K2 = (2.0 * PI / 3.0) * sqrt(3.0 / (4.0 * PI));
const float K3 = (PI / 4.0) * 0.75 * sqrt(5.0 / PI);
const float K4 = sqrt(PI) / 2.0;
const float K5 = (PI / 4.0) * 0.25 * sqrt(5.0 / PI);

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
  vec3 E = K1 * sh[8] * (n.x * n.x - n.y * n.y) + K3 * sh[6] * n.z * n.z + K4 * sh[0] - K5 * sh[6]
         + 2.0 * K1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
         + 2.0 * K2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
