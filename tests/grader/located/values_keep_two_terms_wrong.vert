// expect: term_mismatch @ vec3 b1 = 2.0 * k2 * (sh[3] * x + sh[1] * z + sh[2] * y); || vec3 b2 = 2.0 * k1 * (sh[4] * x * y + sh[5] * x * z + sh[7] * y * z);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 b0 = k4 * sh[0] - k5 * sh[6] + k3 * sh[6] * z * z;
  vec3 b1 = 2.0 * k2 * (sh[3] * x + sh[1] * z + sh[2] * y);
  vec3 b2 = 2.0 * k1 * (sh[4] * x * y + sh[5] * x * z + sh[7] * y * z);
  vec3 b3 = k1 * sh[8] * (x * x - y * y);
  idiff = vec3(0.8) * (b0 + b1 + b2 + b3);
  gl_Position = mc * pv;
}
