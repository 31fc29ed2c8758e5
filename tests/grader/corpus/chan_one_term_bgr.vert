#version 410 core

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
  const float c1 = 0.429043;
  const float c2 = 0.511664;
  const float c3 = 0.743125;
  const float c4 = 0.886227;
  const float c5 = 0.247708;
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = c4 * sh[0];
  e += 2.0 * c2 * (sh[1] * n.y + sh[2] * n.z + sh[3].bgr * n.x);
  e += 2.0 * c1 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z);
  e += c1 * sh[8] * (n.x * n.x - n.y * n.y);
  e += c3 * sh[6] * n.z * n.z - c5 * sh[6];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
