#version 410 core
// heldout: fail term_mismatch
// line: const float K1x2 = 0.585086;
// why: 2 k1 precomputed by hand as 0.585086 (0.858086 with two digits swapped)

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

const float K1 = 0.429043;
const float K1x2 = 0.585086;
const float K2x2 = 1.023328;
const float K3 = 0.743125;
const float K4 = 0.886227;
const float K5 = 0.247708;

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
  float x = n.x, y = n.y, z = n.z;
  vec3 E = K1 * sh[8] * (x * x - y * y) + K3 * sh[6] * z * z + K4 * sh[0] - K5 * sh[6]
         + K1x2 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + K2x2 * (sh[3] * x + sh[1] * y + sh[2] * z);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
