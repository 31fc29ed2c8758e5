#version 410 core
// heldout: fail term_mismatch
// line: - 0.247708 * sh[6]
// why: the basis form already holds the -1 of 0.315392 (3z^2 - 1); the slide's -k5 L20 subtracted again on top
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float PI = 3.14159265358979;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  float Y[9];
  Y[0] = 0.282095;
  Y[1] = 0.488603 * y;
  Y[2] = 0.488603 * z;
  Y[3] = 0.488603 * x;
  Y[4] = 1.092548 * x * y;
  Y[5] = 1.092548 * y * z;
  Y[6] = 0.315392 * (3.0 * z * z - 1.0);
  Y[7] = 1.092548 * x * z;
  Y[8] = 0.546274 * (x * x - y * y);

  vec3 E = PI * sh[0] * Y[0]
         + (2.0 * PI / 3.0) * (sh[1] * Y[1] + sh[2] * Y[2] + sh[3] * Y[3])
         + (PI / 4.0) * (sh[4] * Y[4] + sh[5] * Y[5] + sh[6] * Y[6] + sh[7] * Y[7] + sh[8] * Y[8])
         - 0.247708 * sh[6];

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
