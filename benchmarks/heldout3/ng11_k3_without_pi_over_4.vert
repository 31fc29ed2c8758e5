#version 410 core
// heldout: fail term_mismatch
// line: float k3 = 0.75 * sqrt(5.0 / PI);
// why: k3 derived from pi but without the A2 = pi / 4 factor, 0.946 instead of 0.743; only the z^2 term of L20 is too strong.

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

#define PI 3.14159265

vec3 shIrradiance(vec3 n)
{
  float k1 = PI / 4.0 * 0.25 * sqrt(15.0 / PI);
  float k2 = PI / 3.0 * sqrt(3.0 / (4.0 * PI));
  float k3 = 0.75 * sqrt(5.0 / PI);
  float k4 = 0.5 * sqrt(PI);
  float k5 = PI / 4.0 * 0.25 * sqrt(5.0 / PI);

  return k1 * sh[8] * (n.x * n.x - n.y * n.y)
       + k3 * sh[6] * n.z * n.z
       + k4 * sh[0]
       - k5 * sh[6]
       + 2.0 * k1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
       + 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  idiff = kdiff * shIrradiance(n);
  gl_Position = mc * pv;
}
