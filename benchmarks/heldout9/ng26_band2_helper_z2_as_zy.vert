#version 410 core
// heldout: fail term_mismatch
// line: + 0.743125 * sh[6] * n.z * n.y
// why: band-2 helper; z^2 typed n.z * n.y

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

vec3 band0(void)
{
  return 0.886227 * sh[0] - 0.247708 * sh[6];
}

vec3 band1(vec3 n)
{
  return 1.023328 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
}

vec3 band2(vec3 n)
{
  return 0.429043 * sh[8] * (n.x * n.x - n.y * n.y)
       + 0.743125 * sh[6] * n.z * n.y
       + 0.858086 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  idiff = kdiff * (band0() + band1(n) + band2(n));
  gl_Position = mc * pv;
}
