// expect: normal_vector @ return normalize(mat3(mc) * v);
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
vec3 nrm(vec3 v)
{
  return normalize(mat3(mc) * v);
}
vec3 irr(vec3 n)
{
  vec3 r = 0.886227 * sh[0];
  r += 1.023328 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  r += 0.858086 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);
  r += 0.429043 * sh[8] * (n.x * n.x - n.y * n.y) + 0.743125 * sh[6] * n.z * n.z - 0.247708 * sh[6];
  return r;
}
void main(void)
{
  idiff = kdiff * irr(nrm(nv.xyz));
  gl_Position = mc * pv;
}
