#version 410 core
// heldout: fail term_mismatch
// line: vec3 E = quad + lin + con; | vec3 mixed =
// debatable: the computed-but-unused term's line or the sum's line; both accepted
// why: the xy, yz, xz terms are computed into `mixed` but never added

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  vec3 con = 0.886227 * sh[0] - 0.247708 * sh[6];
  vec3 lin = 1.023328 * (sh[3] * x + sh[1] * y + sh[2] * z);
  vec3 quad = 0.429043 * sh[8] * (x * x - y * y) + 0.743125 * sh[6] * z * z;
  vec3 mixed = 0.858086 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z);

  vec3 E = quad + lin + con;
  idiff = vec3(0.8, 0.8, 0.8) * E;
  gl_Position = mc * pv;
}
