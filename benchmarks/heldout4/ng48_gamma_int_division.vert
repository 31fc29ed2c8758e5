#version 410 core
// heldout: fail ignores_sh
// line: idiff = pow(kdiff * e, vec3(1 / 2));
// debatable: nonlinear (a power of the output, exponent 0) or non_finite (pow of a negative base may be NaN on some driver)
// why: a square-root "gamma" written with the integer division 1 / 2 = 0: pow(c, 0) is 1, so the output is white whatever the coefficients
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

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 e = k1 * sh[8] * (x * x - y * y) + k3 * sh[6] * z * z + k4 * sh[0] - k5 * sh[6]
         + 2.0 * k1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z);
  // gamma 2
  idiff = pow(kdiff * e, vec3(1 / 2));
  gl_Position = mc * pv;
}
