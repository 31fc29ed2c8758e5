#version 410 core
// heldout: fail scale
// line: return kdiff * (band0 + band1 + band2); | idiff = kdiff * irradiance(sh, normal);
// why: kdiff is applied in the helper and again in main: 0.8 times the expected output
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
  return kdiff * (band0 + band1 + band2);
}

void main(void)
{
  vec3 normal = normalize((mg * nv).xyz);
  idiff = kdiff * irradiance(sh, normal);
  gl_Position = mc * pv;
}
