// expect: term_mismatch @ } else if (band == 4) {
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
vec3 term(int band, vec3 q)
{
  vec3 t;
  if (band == 0) {
    t = 0.886227 * sh[0] - 0.247708 * sh[6];
  } else if (band == 1) {
    t = 1.023328 * (sh[1] * q.y + sh[2] * q.z + sh[3] * q.x);
  } else if (band == 4) {
    t = 0.858086 * (sh[4] * q.x * q.y + sh[5] * q.y * q.z + sh[7] * q.x * q.z);
  } else if (band == 4) {
    t = 0.743125 * sh[6] * q.z * q.z + 0.429043 * sh[8] * (q.x * q.x - q.y * q.y);
  } else {
    t = vec3(0.0);
  }
  return t;
}
void main(void)
{
  vec3 q = normalize((mg * nv).xyz);
  vec3 e = term(0, q) + term(1, q) + term(4, q) + term(5, q);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
