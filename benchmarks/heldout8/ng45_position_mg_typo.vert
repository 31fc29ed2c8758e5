#version 410 core
// heldout: fail position_changed
// line: gl_Position = mg * pv;
// why: mg (normal matrix) typed for mc in the position

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float c1 = 0.429043;
const float c2 = 0.511664;
const float c3 = 0.743125;
const float c4 = 0.886227;
const float c5 = 0.247708;

void main(void)
{
  gl_Position = mg * pv;

  vec3 N = normalize((mg * nv).xyz);
  vec3 E = c4 * sh[0] - c5 * sh[6]
         + 2.0 * c2 * (sh[1] * N.y + sh[2] * N.z + sh[3] * N.x)
         + 2.0 * c1 * (sh[4] * N.x * N.y + sh[5] * N.y * N.z + sh[7] * N.x * N.z)
         + c3 * sh[6] * N.z * N.z
         + c1 * sh[8] * (N.x * N.x - N.y * N.y);
  idiff = kdiff * E;
}
