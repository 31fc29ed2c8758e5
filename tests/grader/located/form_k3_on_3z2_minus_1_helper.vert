// expect: term_mismatch @ k3 * sh[6] * (3.0 * v.z * v.z - 1.0)
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
vec3 band2(vec3 v)
{
  // L20 in the Y20 form
  vec3 r = k3 * sh[6] * (3.0 * v.z * v.z - 1.0);
  r += k1 * sh[8] * (v.x * v.x - v.y * v.y);
  r += 2.0 * k1 * (sh[4] * v.x * v.y + sh[7] * v.x * v.z + sh[5] * v.y * v.z);
  return r;
}
void main(void)
{
  vec3 v = normalize((mg * nv).xyz);
  vec3 e = k4 * sh[0] + 2.0 * k2 * (sh[3] * v.x + sh[1] * v.y + sh[2] * v.z) + band2(v);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
