#version 410 core
// heldout: fail term_mismatch
// line: idiff = kdiff * e;
// why: the output is assigned after bands 0 and 1; band 2 is added to e afterwards and never reaches idiff

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  // l = 0, 1
  vec3 e = 0.886227 * sh[0] + 1.023328 * (sh[3] * x + sh[1] * y + sh[2] * z);
  idiff = kdiff * e;

  // l = 2
  e += 0.429043 * sh[8] * (x * x - y * y) + 0.743125 * sh[6] * z * z - 0.247708 * sh[6];
  e += 0.858086 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z);

  gl_Position = mc * pv;
}
