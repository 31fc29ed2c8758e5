#version 410 core
// heldout: fail output_not_written
// line: if (sh[0] == vec3(0.0)) return;
// why: the helper returns before writing its out parameter when L00 is zero, so idiff is left unwritten for a black environment
//
// ggsample10: a function of the coefficient array and the normal
//

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

// irradiance for a unit normal n from the nine coefficients in L
vec3 irradiance(const in vec3 L[10], const in vec3 n)
{
  float x = n.x, y = n.y, z = n.z;
  vec3 band0 = k4 * L[0] - k5 * L[6];
  vec3 band1 = 2.0 * k2 * (L[3] * x + L[1] * y + L[2] * z);
  vec3 band2 = k1 * L[8] * (x * x - y * y) + k3 * L[6] * z * z
             + 2.0 * k1 * (L[4] * x * y + L[7] * x * z + L[5] * y * z);
  return band0 + band1 + band2;
}

// writes the colour; nothing to do while no environment is loaded
void shade(vec3 n, out vec3 colour)
{
  if (sh[0] == vec3(0.0)) return;
  colour = kdiff * irradiance(sh, n);
}

void main(void)
{
  vec3 normal = normalize((mg * nv).xyz);
  shade(normal, idiff);
  gl_Position = mc * pv;
}
