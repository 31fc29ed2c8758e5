// expect: term_mismatch @ const float K3 = (PI / 4.0) * 0.75 * sqrt(5.0 * PI);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

const float PI = 3.1415926535;
const float K1 = (PI / 4.0) * 0.25 * sqrt(15.0 / PI);
const float K2 = (PI / 3.0) * sqrt(3.0 / (4.0 * PI));
const float K3 = (PI / 4.0) * 0.75 * sqrt(5.0 * PI);
const float K4 = PI * sqrt(1.0 / (4.0 * PI));
const float K5 = (PI / 4.0) * 0.25 * sqrt(5.0 / PI);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 l0 = K4 * sh[0];
  vec3 l1 = 2.0 * K2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  vec3 l2 = K1 * sh[8] * (n.x * n.x - n.y * n.y)
          + K3 * sh[6] * n.z * n.z
          - K5 * sh[6]
          + 2.0 * K1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);
  idiff = kdiff * (l0 + l1 + l2);
  gl_Position = mc * pv;
}
