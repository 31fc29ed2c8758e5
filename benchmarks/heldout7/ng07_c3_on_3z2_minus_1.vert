#version 410 core
// heldout: fail term_mismatch
// line: vec3 L20term = c3 * sh[6] * (3.0 * z * z - 1.0);
// why: the (3z^2 - 1) form of the L20 term needs c5 in front; the student kept c3 there
//      (and left out the separate -c5 L20, as that form requires)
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
  float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227;

  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  vec3 L22term = c1 * sh[8] * (x * x - y * y);
  vec3 L20term = c3 * sh[6] * (3.0 * z * z - 1.0);
  vec3 L00term = c4 * sh[0];
  vec3 cross = 2.0 * c1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z);
  vec3 lin = 2.0 * c2 * (sh[3] * x + sh[1] * y + sh[2] * z);

  idiff = kdiff * (L22term + L20term + L00term + cross + lin);
  gl_Position = mc * pv;
}
