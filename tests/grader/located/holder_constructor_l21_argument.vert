// expect: term_mismatch @ sh[5],  // L21
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
struct SH9 { vec3 L00, L1m1, L10, L11, L2m2, L2m1, L20, L21, L22; };
vec3 irradiance(SH9 c, vec3 n)
{
  return 0.429043 * c.L22 * (n.x * n.x - n.y * n.y) + 0.743125 * c.L20 * n.z * n.z
       + 0.886227 * c.L00 - 0.247708 * c.L20
       + 0.858086 * (c.L2m2 * n.x * n.y + c.L21 * n.x * n.z + c.L2m1 * n.y * n.z)
       + 1.023328 * (c.L11 * n.x + c.L1m1 * n.y + c.L10 * n.z);
}
void main(void)
{
  SH9 c = SH9(sh[0],
              sh[1], sh[2], sh[3],
              sh[4],
              sh[5],
              sh[6],
              sh[5],  // L21
              sh[8]);
  idiff = kdiff * irradiance(c, normalize((mg * nv).xyz));
  gl_Position = mc * pv;
}
