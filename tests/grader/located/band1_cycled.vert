// expect: term_mismatch @ sh[2] * y
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
void main(void)
{
  float k1 = 0.429043;
  float k2 = 0.511664;
  float k3 = 0.743125;
  float k4 = 0.886227;
  float k5 = 0.247708;
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x;
  float y = n.y;
  float z = n.z;
  vec3 l0 = k4 * sh[0];
  vec3 l1 = 2.0 * k2 * (sh[2] * y + sh[0] * z + sh[1] * x);
  vec3 l2 = k1 * sh[8] * (x * x - y * y) + k3 * sh[6] * z * z - k5 * sh[6]
          + 2.0 * k1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z);
  idiff = kdiff * (l0 + l1 + l2);
  gl_Position = mc * pv;
}
