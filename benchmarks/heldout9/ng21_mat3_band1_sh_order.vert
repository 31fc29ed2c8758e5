#version 410 core
// heldout: fail term_mismatch
// line: mat3 B1 = mat3(sh[1], sh[2], sh[3]);
// why: band 1 as a mat3 of coefficient columns times n; columns in sh order give x L1-1 + y L10 + z L11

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
  mat3 B1 = mat3(sh[1], sh[2], sh[3]);
  vec3 band1 = 1.023328 * (B1 * n);
  vec3 band2 = 0.429043 * sh[8] * (n.x * n.x - n.y * n.y) + 0.743125 * sh[6] * n.z * n.z - 0.247708 * sh[6]
             + 0.858086 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);
  idiff = kdiff * (0.886227 * sh[0] + band1 + band2);
  gl_Position = mc * pv;
}
