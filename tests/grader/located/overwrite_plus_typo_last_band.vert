// expect: term_mismatch @ irr =+ 1.023328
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
  vec3 N = normalize((mg * nv).xyz);
  vec3 irr = 0.886227 * sh[0];
  irr += 0.858086 * (sh[4] * N.x * N.y + sh[5] * N.y * N.z + sh[7] * N.x * N.z);
  irr += 0.743125 * sh[6] * N.z * N.z - 0.247708 * sh[6] + 0.429043 * sh[8] * (N.x * N.x - N.y * N.y);
  irr =+ 1.023328 * (sh[1] * N.y + sh[2] * N.z + sh[3] * N.x);
  idiff = kdiff * irr;
  gl_Position = mc * pv;
}
