#version 410 core
// heldout: fail ignores_sh
// line: idiff = kdiff * mix(ground, sky, 0.5 + 0.5 * n.y);
// why: a sky/ground hemisphere light instead of the SH irradiance; sh is declared but never read

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const vec3 kdiff = vec3(0.8, 0.8, 0.8);
const vec3 sky = vec3(0.6, 0.7, 0.9);
const vec3 ground = vec3(0.3, 0.25, 0.2);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  idiff = kdiff * mix(ground, sky, 0.5 + 0.5 * n.y);
  gl_Position = mc * pv;
}
