#version 410 core
// heldout: fail term_mismatch
// line: #define HALF (1 / 2)
// why: k4 = sqrt(pi) / 2 written with HALF = (1 / 2), an integer division: k4 = 0 and L00 is lost
#define PI 3.14159265
#define HALF (1 / 2)
#define QUARTER 0.25

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  float k1 = PI * QUARTER * QUARTER * sqrt(15.0 / PI);
  float k2 = (PI / 3.0) * sqrt(3.0 / (4.0 * PI));
  float k3 = PI * QUARTER * 0.75 * sqrt(5.0 / PI);
  float k4 = sqrt(PI) * HALF;
  float k5 = PI * QUARTER * QUARTER * sqrt(5.0 / PI);

  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 e = k1 * sh[8] * (x * x - y * y) + k3 * sh[6] * z * z + k4 * sh[0] - k5 * sh[6]
         + 2.0 * k1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
