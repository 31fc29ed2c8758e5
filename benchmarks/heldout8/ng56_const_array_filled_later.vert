#version 410 core
// heldout: fail compile_error
// line: const float K[5];
// why: a const must be initialised where it is declared; the student fills it in main

const vec3 kdiff = vec3(0.8, 0.8, 0.8);
const float K[5];

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

void main(void)
{
  K[0] = 0.429043;
  K[1] = 0.511664;
  K[2] = 0.743125;
  K[3] = 0.886227;
  K[4] = 0.247708;

  vec3 n = normalize((mg * nv).xyz);
  vec3 E = K[0] * sh[8] * (n.x * n.x - n.y * n.y) + K[2] * sh[6] * n.z * n.z + K[3] * sh[0] - K[4] * sh[6]
         + 2.0 * K[0] * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
         + 2.0 * K[1] * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
