#version 410 core
// heldout: pass
// why: different but equivalent algebra for a unit normal: z^2 written as 1 - x^2 - y^2, x^2 - y^2 as (x + y)(x - y), the two L20 terms combined into (k3 - k5) - k3 (x^2 + y^2).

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

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  float rho2 = x * x + y * y;               // = 1 - z^2 on the unit sphere

  vec3 e = k4 * sh[0]
         + sh[6] * ((k3 - k5) - k3 * rho2)  // k3 z^2 - k5
         + k1 * sh[8] * (x + y) * (x - y)
         + 2.0 * k1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z);

  idiff = kdiff * e;
  gl_Position = mc * pv;
}
