#version 410 core
// heldout: fail term_mismatch
// line: (z * z - 1 / 3)
// debatable: extra_term is not meant; the k5 term is what goes missing, so term_mismatch (k5_missing) on this line
// why: the student used k5 = k3 / 3 to write the L20 term as k3 L20 (z^2 - 1/3), but 1 / 3 is an integer division, 0, so -k5 L20 is lost.

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  // k5 = k3 / 3, so k3 z^2 - k5 = k3 (z^2 - 1/3)
  vec3 e = k4 * sh[0]
         + k3 * sh[6] * (z * z - 1 / 3)
         + k1 * sh[8] * (x * x - y * y)
         + 2.0 * k1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z);

  idiff = kdiff * e;
  gl_Position = mc * pv;
}
