#version 410 core
// heldout: fail uninitialized_read
// line: vec3 E;
// debatable: the docs make an uninitialised read a warning; the output is undefined (GLSL gives E no value), so the grade cannot pass, but which error comes first depends on what the driver made of it
// why: the accumulator E is declared without a value and then only added to

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  vec3 E;
  E += 0.886227 * sh[0];
  E += 1.023328 * (sh[3] * x + sh[1] * y + sh[2] * z);
  E += 0.858086 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z);
  E += 0.429043 * sh[8] * (x * x - y * y);
  E += 0.743125 * sh[6] * z * z - 0.247708 * sh[6];

  idiff = vec3(0.8) * E;
  gl_Position = mc * pv;
}
