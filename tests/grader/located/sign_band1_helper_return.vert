// expect: term_mismatch @ return -1.023328 * (sh[3] * d.x + sh[1] * d.y + sh[2] * d.z);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
vec3 band0(vec3 d) { return 0.886227 * sh[0] - 0.247708 * sh[6]; }
vec3 band1(vec3 d) { return -1.023328 * (sh[3] * d.x + sh[1] * d.y + sh[2] * d.z); }
vec3 band2(vec3 d)
{
  return 0.429043 * sh[8] * (d.x * d.x - d.y * d.y) + 0.743125 * sh[6] * d.z * d.z
       + 0.858086 * (sh[4] * d.x * d.y + sh[5] * d.y * d.z + sh[7] * d.x * d.z);
}
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  idiff = kdiff * (band0(n) + band1(n) + band2(n));
  gl_Position = mc * pv;
}
