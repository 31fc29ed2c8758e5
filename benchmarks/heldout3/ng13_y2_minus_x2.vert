#version 410 core
// heldout: fail term_mismatch
// line: sh[8] * (y * y - x * x)
// why: the L22 polynomial written y^2 - x^2 instead of x^2 - y^2; the sign of the L22 term is wrong.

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
  const float k1 = 0.429043;
  const float k2 = 0.511664;
  const float k3 = 0.743125;
  const float k4 = 0.886227;
  const float k5 = 0.247708;

  vec3 n = normalize((mg * nv).xyz);
  float x = n.x;
  float y = n.y;
  float z = n.z;

  vec3 band2 = k1 * sh[8] * (y * y - x * x)
             + k3 * sh[6] * z * z - k5 * sh[6]
             + 2.0 * k1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z);
  vec3 band1 = 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z);
  vec3 band0 = k4 * sh[0];

  idiff = kdiff * (band0 + band1 + band2);
  gl_Position = mc * pv;
}
