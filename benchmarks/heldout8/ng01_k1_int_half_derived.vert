#version 410 core
// heldout: fail term_mismatch
// line: const float K1 = 1 / 2 * 0.858086;
// why: k1 derived from 2 k1 with an integer division first: 1 / 2 is 0, so k1 is 0 (L22 and the cross terms lost)

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

// 2 k1 = 0.858086 and 2 k2 = 1.023328 are in my notes, halve them
const float K1 = 1 / 2 * 0.858086;
const float K2 = 1.023328 / 2.0;
const float K3 = 0.743125;
const float K4 = 0.886227;
const float K5 = 0.247708;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 e = K1 * sh[8] * (x * x - y * y) + K3 * sh[6] * z * z + K4 * sh[0] - K5 * sh[6]
         + 2.0 * K1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 2.0 * K2 * (sh[3] * x + sh[1] * y + sh[2] * z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
