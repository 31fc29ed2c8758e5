// expect: term_mismatch @ #define QUARTER (1 / 4)
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
#define PI 3.14159265
#define QUARTER (1 / 4)
const vec3 kdiff = vec3(0.8);
const float k1 = PI / 4.0 * 0.5 * sqrt(15.0 / PI) * 0.5;
const float k2 = PI / 3.0 * sqrt(3.0 / (4.0 * PI));
const float k3 = PI / 4.0 * 0.75 * sqrt(5.0 / PI);
const float k4 = PI * 0.5 / sqrt(PI);
const float k5 = QUARTER * PI / 4.0 * sqrt(5.0 / PI);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = k4 * sh[0] - k5 * sh[6]
         + 2.0 * k2 * (sh[1] * n.y + sh[2] * n.z + sh[3] * n.x)
         + 2.0 * k1 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z)
         + k3 * sh[6] * n.z * n.z + k1 * sh[8] * (n.x * n.x - n.y * n.y);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
