// expect: term_mismatch @ kB = 0.492043,
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float kA = 0.886227, kB = 0.492043, kC = 0.511664, kD = 0.743125, kE = 0.247708;
const vec3 kdiff = vec3(0.8);
vec3 band2(vec3 n)
{
  return 2.0 * kB * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z)
       + kD * sh[6] * n.z * n.z - kE * sh[6] + kB * sh[8] * (n.x * n.x - n.y * n.y);
}
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = kA * sh[0] + 2.0 * kC * (sh[1] * n.y + sh[2] * n.z + sh[3] * n.x) + band2(n);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
