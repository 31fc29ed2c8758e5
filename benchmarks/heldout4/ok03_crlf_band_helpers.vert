#version 410 core
// heldout: pass
// why: one helper per band, CRLF line ends

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

// band 0 (and the constant part of L20)
vec3 band0()
{
  return 0.886227 * sh[0] - 0.247708 * sh[6];
}

// band 1
vec3 band1(vec3 n)
{
  return 2.0 * 0.511664 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
}

// band 2
vec3 band2(vec3 n)
{
  vec3 s = 0.429043 * sh[8] * (n.x * n.x - n.y * n.y) + 0.743125 * sh[6] * n.z * n.z;
  s += 2.0 * 0.429043 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);
  return s;
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  idiff = kdiff * (band0() + band1(n) + band2(n));
  gl_Position = mc * pv;
}
