#version 410 core
// heldout: fail term_mismatch
// line: float dxy = (x - y) * (x - y);
// why: x^2 - y^2 is written (x - y)^2; the variable's use is right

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
  float x = n.x, y = n.y, z = n.z;

  // polynomials
  float dxy = (x - y) * (x - y);
  float zz = z * z;
  float xy = x * y, yz = y * z, xz = x * z;

  vec3 E = 0.429043 * sh[8] * dxy + 0.743125 * sh[6] * zz + 0.886227 * sh[0] - 0.247708 * sh[6]
         + 0.858086 * (sh[4] * xy + sh[7] * xz + sh[5] * yz)
         + 1.023328 * (sh[3] * x + sh[1] * y + sh[2] * z);

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
