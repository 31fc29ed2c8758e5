// expect: term_mismatch @ const K P = K(0.511664, 0.429043, 0.743125, 0.886227, 0.247708);
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
struct K { float k1, k2, k3, k4, k5; };
const K P = K(0.511664, 0.429043, 0.743125, 0.886227, 0.247708);
vec3 irradiance(vec3 n)
{
  return P.k4 * sh[0] + 2.0 * P.k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z)
       + 2.0 * P.k1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
       + P.k1 * sh[8] * (n.x * n.x - n.y * n.y) + P.k3 * sh[6] * n.z * n.z - P.k5 * sh[6];
}
void main(void)
{
  idiff = kdiff * irradiance(normalize((mg * nv).xyz));
  gl_Position = mc * pv;
}
