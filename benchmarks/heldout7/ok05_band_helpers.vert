#version 410 core
// heldout: pass
// why: one helper function per band
const vec3 kdiff = vec3(0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

vec3 band0()
{
  return 0.886227 * sh[0];
}

vec3 band1(vec3 n)
{
  return 2.0 * 0.511664 * (sh[1] * n.y + sh[2] * n.z + sh[3] * n.x);
}

vec3 band2(vec3 n)
{
  vec3 b = 0.429043 * sh[8] * (n.x * n.x - n.y * n.y);
  b += 0.743125 * sh[6] * n.z * n.z - 0.247708 * sh[6];
  b += 2.0 * 0.429043 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z);
  return b;
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  idiff = kdiff * (band0() + band1(n) + band2(n));
  gl_Position = mc * pv;
}
