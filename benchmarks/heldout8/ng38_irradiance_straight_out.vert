#version 410 core
// heldout: fail scale
// line: idiff = irradiance;
// why: the irradiance is written out without the material's kdiff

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

  vec3 irradiance = 0.886227 * sh[0]
    + 1.023328 * (sh[1] * n.y + sh[2] * n.z + sh[3] * n.x)
    + 0.858086 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z)
    + 0.743125 * sh[6] * n.z * n.z - 0.247708 * sh[6]
    + 0.429043 * sh[8] * (n.x * n.x - n.y * n.y);

  idiff = irradiance;
  gl_Position = mc * pv;
}
