#version 410 core
// heldout: fail nonlinear
// line: if (E.r > 1.0) E.r = 1.0; | if (E.g > 1.0) E.g = 1.0; | if (E.b > 1.0) E.b = 1.0;
// why: each channel is cut at 1 by hand (three ifs), a clamp at 1; all three lines are the one mistake
// debatable: the three if lines are one mistake; all three are accepted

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
  vec3 E = 0.886227 * sh[0] - 0.247708 * sh[6]
         + 1.023328 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z)
         + 0.858086 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z)
         + 0.743125 * sh[6] * n.z * n.z
         + 0.429043 * sh[8] * (n.x * n.x - n.y * n.y);

  // 白飛び防止
  if (E.r > 1.0) E.r = 1.0;
  if (E.g > 1.0) E.g = 1.0;
  if (E.b > 1.0) E.b = 1.0;

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
