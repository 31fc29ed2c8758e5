// expect: term_mismatch @ + 2.0 * k1 * (c[5] * n.x * n.y
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
// c: the coefficients, as uploaded
vec3 shade(vec3 c[10], vec3 n)
{
  return k4 * c[0] - k5 * c[6] + k3 * c[6] * n.z * n.z + k1 * c[8] * (n.x * n.x - n.y * n.y)
       + 2.0 * k1 * (c[5] * n.x * n.y + c[7] * n.x * n.z + c[5] * n.y * n.z)
       + 2.0 * k2 * (c[3] * n.x + c[1] * n.y + c[2] * n.z);
}
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  idiff = kdiff * shade(sh, n);
  gl_Position = mc * pv;
}
