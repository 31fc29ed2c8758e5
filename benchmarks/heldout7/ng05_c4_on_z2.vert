#version 410 core
// heldout: fail term_mismatch
// line: e += 0.886227 * sh[6] * n.z * n.z;
// why: c4's value typed on the L20 z^2 term where c3 (0.743125) goes
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const vec3 kdiff = vec3(0.8);

void main()
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = 0.886227 * sh[0];
  e -= 0.247708 * sh[6];
  e += 0.429043 * sh[8] * (n.x * n.x - n.y * n.y);
  e += 0.886227 * sh[6] * n.z * n.z;
  e += 0.858086 * sh[4] * n.x * n.y;
  e += 0.858086 * sh[7] * n.x * n.z;
  e += 0.858086 * sh[5] * n.y * n.z;
  e += 1.023328 * sh[3] * n.x;
  e += 1.023328 * sh[1] * n.y;
  e += 1.023328 * sh[2] * n.z;
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
