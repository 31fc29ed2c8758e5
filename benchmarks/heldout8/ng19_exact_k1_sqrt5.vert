#version 410 core
// heldout: fail term_mismatch
// line: float k1 = (pi / 4.0) * (1.0 / 4.0) * sqrt(5.0 / pi);
// why: k1 needs sqrt(15 / pi); sqrt(5 / pi) (k5's) makes it k5, and k1 is on L22 and the cross terms

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

void main(void)
{
  float pi = 3.14159265;
  float k1 = (pi / 4.0) * (1.0 / 4.0) * sqrt(5.0 / pi);
  float k2 = (pi / 3.0) * sqrt(3.0 / (4.0 * pi));
  float k3 = (pi / 4.0) * (3.0 / 4.0) * sqrt(5.0 / pi);
  float k4 = sqrt(pi) / 2.0;
  float k5 = (pi / 4.0) * (1.0 / 4.0) * sqrt(5.0 / pi);

  vec3 kdiff = vec3(0.8, 0.8, 0.8);
  vec3 n = normalize((mg * nv).xyz);

  vec3 E = k1 * sh[8] * (n.x * n.x - n.y * n.y) + k3 * sh[6] * n.z * n.z + k4 * sh[0] - k5 * sh[6]
         + 2.0 * k1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
         + 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
