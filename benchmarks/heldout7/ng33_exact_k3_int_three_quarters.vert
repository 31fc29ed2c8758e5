#version 410 core
// heldout: fail term_mismatch
// line: const float k3 = (PI / 4.0) * (3 / 4) * sqrt(5.0 / PI);
// why: 3 / 4 is an integer division (0), so k3 is 0 and the L20 z^2 term vanishes
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float PI = 3.14159265359;
const float k1 = (PI / 4.0) * 0.25 * sqrt(15.0 / PI);
const float k2 = (PI / 3.0) * sqrt(3.0 / (4.0 * PI));
const float k3 = (PI / 4.0) * (3 / 4) * sqrt(5.0 / PI);
const float k4 = sqrt(PI) / 2.0;
const float k5 = (PI / 4.0) * 0.25 * sqrt(5.0 / PI);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 E = k1 * sh[8] * (x * x - y * y) + k3 * sh[6] * z * z + k4 * sh[0] - k5 * sh[6]
         + 2.0 * k1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
