#version 410 core
// heldout: pass
// why: k3 z^2 - k5 regrouped as k5 (3 z^2 - 1), kdiff applied with *=, if/else both writing

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 lin = sh[3] * n.x + sh[1] * n.y + sh[2] * n.z;
  vec3 quad = sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z;
  vec3 zonal = 0.247708 * sh[6] * (3.0 * n.z * n.z - 1.0);
  vec3 result = 0.886227 * sh[0] + zonal + 0.429043 * sh[8] * (n.x * n.x - n.y * n.y);
  if (n.z >= 0.0)
  {
    result += 1.023328 * lin + 0.858086 * quad;
  }
  else
  {
    result += 0.858086 * quad + 1.023328 * lin;
  }
  idiff = result;
  idiff *= vec3(0.8, 0.8, 0.8);
  gl_Position = mc * pv;
}
