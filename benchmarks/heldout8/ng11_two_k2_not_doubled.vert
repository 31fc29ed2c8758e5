#version 410 core
// heldout: fail term_mismatch
// line: const float TWO_K2 = 0.511664;
// why: the constant named 2 k2 holds k2 (it should be 1.023328); its use is right

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

// precomputed products of the slide's constants
const float K1     = 0.429043;
const float TWO_K1 = 0.858086;
const float TWO_K2 = 0.511664;
const float K3     = 0.743125;
const float K4     = 0.886227;
const float K5     = 0.247708;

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
         + TWO_K1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
         + TWO_K2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
