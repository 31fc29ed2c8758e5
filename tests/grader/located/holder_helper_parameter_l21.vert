// expect: term_mismatch @ sh[4], sh[5], sh[6], sh[5], sh[8]);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
vec3 irradiance(vec3 n, vec3 L00, vec3 L1m1, vec3 L10, vec3 L11, vec3 L2m2, vec3 L2m1, vec3 L20, vec3 L21, vec3 L22)
{
  return 0.886227 * L00 - 0.247708 * L20 + 0.743125 * L20 * n.z * n.z
       + 1.023328 * (L11 * n.x + L1m1 * n.y + L10 * n.z)
       + 0.858086 * (L2m2 * n.x * n.y + L2m1 * n.y * n.z + L21 * n.x * n.z)
       + 0.429043 * L22 * (n.x * n.x - n.y * n.y);
}
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  idiff = kdiff * irradiance(n, sh[0], sh[1], sh[2], sh[3],
                             sh[4], sh[5], sh[6], sh[5], sh[8]);
  gl_Position = mc * pv;
}
