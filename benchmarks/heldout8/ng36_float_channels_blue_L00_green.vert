#version 410 core
// heldout: fail channel_mismatch
// line: float b = k4 * sh[0].g - k5 * sh[6].b
// why: three float formulas, one per channel (the blue one copied from the green); in the blue one L00 is still read from the green channel

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  float r = k4 * sh[0].r - k5 * sh[6].r + k3 * sh[6].r * z * z
          + 2.0 * k2 * (sh[3].r * x + sh[1].r * y + sh[2].r * z)
          + 2.0 * k1 * (sh[4].r * x * y + sh[7].r * x * z + sh[5].r * y * z)
          + k1 * sh[8].r * (x * x - y * y);
  float g = k4 * sh[0].g - k5 * sh[6].g + k3 * sh[6].g * z * z
          + 2.0 * k2 * (sh[3].g * x + sh[1].g * y + sh[2].g * z)
          + 2.0 * k1 * (sh[4].g * x * y + sh[7].g * x * z + sh[5].g * y * z)
          + k1 * sh[8].g * (x * x - y * y);
  float b = k4 * sh[0].g - k5 * sh[6].b + k3 * sh[6].b * z * z
          + 2.0 * k2 * (sh[3].b * x + sh[1].b * y + sh[2].b * z)
          + 2.0 * k1 * (sh[4].b * x * y + sh[7].b * x * z + sh[5].b * y * z)
          + k1 * sh[8].b * (x * x - y * y);

  idiff = kdiff * vec3(r, g, b);
  gl_Position = mc * pv;
}
