#version 410 core
// heldout: fail extra_term
// line: + k5 * sh[6] * 3.0 * z * z - 1.0
// why: k5 L20 (3z^2 - 1) written without the brackets: k5 L20 3z^2, then a bare -1 with no coefficient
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
const float k4 = 0.886227;
const float k5 = 0.247708;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 e = k4 * sh[0]
         + k1 * sh[8] * (x * x - y * y)
         + k5 * sh[6] * 3.0 * z * z - 1.0
         + 2.0 * k1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
