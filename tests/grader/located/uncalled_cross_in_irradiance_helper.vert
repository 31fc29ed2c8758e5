// expect: term_mismatch @ return dc(v) + lin(v) + squares(v);
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
#define K1 0.429043
#define K2 0.511664
#define K3 0.743125
#define K4 0.886227
#define K5 0.247708
vec3 dc(vec3 v) { return K4 * sh[0] - K5 * sh[6]; }
vec3 lin(vec3 v) { return 2.0 * K2 * (sh[1] * v.y + sh[2] * v.z + sh[3] * v.x); }
vec3 cross3(vec3 v) { return 2.0 * K1 * (sh[4] * v.x * v.y + sh[5] * v.y * v.z + sh[7] * v.x * v.z); }
vec3 squares(vec3 v) { return K3 * sh[6] * v.z * v.z + K1 * sh[8] * (v.x * v.x - v.y * v.y); }
vec3 irradiance(vec3 v)
{
  return dc(v) + lin(v) + squares(v);
}
void main(void)
{
  vec3 nrm = normalize((mg * nv).xyz);
  idiff = kdiff * irradiance(nrm);
  gl_Position = mc * pv;
}
