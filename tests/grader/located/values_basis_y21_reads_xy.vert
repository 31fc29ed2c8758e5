// expect: term_mismatch @ float Y21 = 1.092548 * n.x * n.y;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
#define PI 3.14159265

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float Y00 = 0.282095;
  float Y1m1 = 0.488603 * n.y;
  float Y10 = 0.488603 * n.z;
  float Y11 = 0.488603 * n.x;
  float Y2m2 = 1.092548 * n.x * n.y;
  float Y2m1 = 1.092548 * n.y * n.z;
  float Y20 = 0.315392 * (3.0 * n.z * n.z - 1.0);
  float Y21 = 1.092548 * n.x * n.y;
  float Y22 = 0.546274 * (n.x * n.x - n.y * n.y);
  vec3 e = 3.14159265 * sh[0] * Y00
         + 2.0943951 * (sh[1] * Y1m1 + sh[2] * Y10 + sh[3] * Y11)
         + 0.78539816 * (sh[4] * Y2m2 + sh[5] * Y2m1 + sh[6] * Y20 + sh[7] * Y21 + sh[8] * Y22);
  idiff = vec3(0.8) * e;
  gl_Position = mc * pv;
}
