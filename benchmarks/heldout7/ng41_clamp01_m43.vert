#version 410 core
// heldout: fail nonlinear
// line: idiff = clamp(kdiff * E, 0.0, 1.0);
// why: the colour clamped to [0, 1] "for the display"; bright environments (Grace Cathedral) go above 1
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
  // linear part as a 3x3 matrix: columns L11, L1-1, L10
  mat3 band1 = mat3(sh[3], sh[1], sh[2]);
  vec3 E = 0.886227 * sh[0] - 0.247708 * sh[6]
         + 1.023328 * (band1 * n)
         + 0.858086 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
         + 0.429043 * sh[8] * (n.x * n.x - n.y * n.y)
         + 0.743125 * sh[6] * n.z * n.z;
  idiff = clamp(kdiff * E, 0.0, 1.0);
  gl_Position = mc * pv;
}
