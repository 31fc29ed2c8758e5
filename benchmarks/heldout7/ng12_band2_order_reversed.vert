#version 410 core
// heldout: fail term_mismatch
// line: vec3 L22 = sh[4]; | vec3 L2_2 = sh[8]; | vec3 L21 = sh[5]; | vec3 L2_1 = sh[7];
// debatable: the student assumed band 2 runs from m = 2 down to m = -2; sh[6] (L20) is right by luck, so four lines change
// why: band 2 read in reverse order: L22 from sh[4], L21 from sh[5], L2-1 from sh[7], L2-2 from sh[8]
//
// 係数の並び: L00, L1-1, L10, L11, L22, L21, L20, L2-1, L2-2 だと思った
//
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
  vec3 L00 = sh[0];
  vec3 L1_1 = sh[1];
  vec3 L10 = sh[2];
  vec3 L11 = sh[3];
  vec3 L22 = sh[4];
  vec3 L21 = sh[5];
  vec3 L20 = sh[6];
  vec3 L2_1 = sh[7];
  vec3 L2_2 = sh[8];

  vec3 n = normalize((mg * nv).xyz);

  const float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;
  vec3 E = c1 * L22 * (n.x * n.x - n.y * n.y) + c3 * L20 * n.z * n.z + c4 * L00 - c5 * L20
         + 2.0 * c1 * (L2_2 * n.x * n.y + L21 * n.x * n.z + L2_1 * n.y * n.z)
         + 2.0 * c2 * (L11 * n.x + L1_1 * n.y + L10 * n.z);

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
