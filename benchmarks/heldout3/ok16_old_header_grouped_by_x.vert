#version 150 core
// heldout: pass
// why: the old #version 150 template header with the explicit-location extension and sh[9]; the sum regrouped as a polynomial in x with y, z coefficients.
#extension GL_ARB_explicit_attrib_location : enable

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[9];

out vec3 idiff;

void main(void)
{
  const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  // E = a + x * (b + x * c), with a, b, c free of x
  vec3 a = k4 * sh[0] - k5 * sh[6] + k3 * sh[6] * z * z - k1 * sh[8] * y * y
         + 2.0 * k1 * sh[5] * y * z + 2.0 * k2 * (sh[1] * y + sh[2] * z);
  vec3 b = 2.0 * k1 * (sh[4] * y + sh[7] * z) + 2.0 * k2 * sh[3];
  vec3 c = k1 * sh[8];

  idiff = kdiff * (a + x * (b + x * c));
  gl_Position = mc * pv;
}
