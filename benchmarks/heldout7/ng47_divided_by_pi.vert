#version 410 core
// heldout: fail scale
// line: idiff = kdiff * E / PI;
// why: the irradiance divided by pi (radiance of a Lambertian surface), which the homework's formula does not do
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float PI = 3.14159265;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
  vec3 E = k4 * sh[0] - k5 * sh[6] + k3 * sh[6] * z * z + k1 * sh[8] * (x * x - y * y)
         + 2.0 * k1 * (sh[4] * x * y + sh[5] * y * z + sh[7] * x * z)
         + 2.0 * k2 * (sh[1] * y + sh[2] * z + sh[3] * x);
  idiff = kdiff * E / PI;
  gl_Position = mc * pv;
}
