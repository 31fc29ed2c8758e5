#version 410 core
// heldout: fail channel_mismatch
// line: vec3 lin = n * B1;
// why: with the coefficients as columns of B1, B1 * n is the sum; n * B1 dots each coefficient's colour with n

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

  // band 1: columns are the x, y, z coefficients
  mat3 B1 = mat3(sh[3], sh[1], sh[2]);
  vec3 lin = n * B1;

  vec3 quad = 0.429043 * sh[8] * (n.x * n.x - n.y * n.y)
            + 0.743125 * sh[6] * n.z * n.z
            + 0.858086 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);

  vec3 E = 0.886227 * sh[0] - 0.247708 * sh[6] + 1.023328 * lin + quad;
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
