#version 410 core
// heldout: fail term_mismatch
// line: c1 = 0.43 | c2 = 0.51 | c3 = 0.74 | c4 = 0.89 | c5 = 0.25
// debatable: every constant is off a little, so any of the five constants' lines is the right place
// why: the constants rounded to two digits (errors of 0.2 to 1 %, above the tolerance)

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float c1 = 0.43;
const float c2 = 0.51;
const float c3 = 0.74;
const float c4 = 0.89;
const float c5 = 0.25;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 e = c1 * sh[8] * (x * x - y * y) + c3 * sh[6] * z * z + c4 * sh[0] - c5 * sh[6]
         + 2.0 * c1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 2.0 * c2 * (sh[3] * x + sh[1] * y + sh[2] * z);
  idiff = vec3(0.8) * e;
  gl_Position = mc * pv;
}
