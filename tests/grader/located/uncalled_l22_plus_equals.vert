// expect: term_mismatch @ e += zzTerm(n);
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;
vec3 ambient() { return c4 * sh[0] - c5 * sh[6]; }
vec3 linear(vec3 n) { return 2.0 * c2 * (sh[1] * n.y + sh[2] * n.z + sh[3] * n.x); }
vec3 mixed(vec3 n) { return 2.0 * c1 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z); }
vec3 zzTerm(vec3 n) { return c3 * sh[6] * n.z * n.z; }
vec3 l22Term(vec3 n)
{
  return c1 * sh[8] * (n.x * n.x - n.y * n.y);
}
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = ambient();
  e += linear(n);
  e += mixed(n);
  e += zzTerm(n);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
