// expect: term_mismatch @ float c20 = 0.25 * sqrt(3.0 / PI);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float PI = 3.14159265;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x;
  float y = n.y;
  float z = n.z;
  // normalisation constants of the real SH basis
  float c00 = 0.5 * sqrt(1.0 / PI);
  float c1 = 0.5 * sqrt(3.0 / PI);
  float c2 = 0.5 * sqrt(15.0 / PI);
  float c20 = 0.25 * sqrt(3.0 / PI);
  float c22 = 0.25 * sqrt(15.0 / PI);
  vec3 band0 = PI * c00 * sh[0];
  vec3 band1 = 2.0 * PI / 3.0 * c1 * (sh[1] * y + sh[2] * z + sh[3] * x);
  vec3 band2 = PI / 4.0 * (c2 * (sh[4] * x * y + sh[5] * y * z + sh[7] * x * z)
             + c20 * sh[6] * (3.0 * z * z - 1.0) + c22 * sh[8] * (x * x - y * y));
  idiff = vec3(0.8) * (band0 + band1 + band2);
  gl_Position = mc * pv;
}
