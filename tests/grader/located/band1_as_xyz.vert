// expect: term_mismatch @ sh[1] * nrm.x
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
  const float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;
  vec3 nrm = normalize((mg * nv).xyz);
  vec3 irr = c4 * sh[0];
  irr += 2.0 * c2 * (sh[1] * nrm.x + sh[2] * nrm.y + sh[3] * nrm.z);
  irr += 2.0 * c1 * (sh[4] * nrm.x * nrm.y + sh[5] * nrm.y * nrm.z + sh[7] * nrm.x * nrm.z);
  irr += c3 * sh[6] * nrm.z * nrm.z - c5 * sh[6];
  irr += c1 * sh[8] * (nrm.x * nrm.x - nrm.y * nrm.y);
  idiff = kdiff * irr;
  gl_Position = mc * pv;
}
