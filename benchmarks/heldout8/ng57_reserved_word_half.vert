#version 410 core
// heldout: fail compile_error
// line: const float half = 0.5;
// why: `half` is a reserved word in GLSL and cannot name a variable

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

// 2 k1 and 2 k2 from the notes
const float k1x2 = 0.858086;
const float k2x2 = 1.023328;
const float half = 0.5;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 E = k1x2 * half * sh[8] * (n.x * n.x - n.y * n.y) + 0.743125 * sh[6] * n.z * n.z
         + 0.886227 * sh[0] - 0.247708 * sh[6]
         + k1x2 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
         + k2x2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
