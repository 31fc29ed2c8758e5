// expect: term_mismatch @ + 0.858086 * c.L2m1 * n.x * n.z
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
struct C9 { vec3 L00, L1m1, L10, L11, L2m2, L2m1, L20, L21, L22; };
void main(void)
{
  C9 c = C9(sh[0], sh[1], sh[2], sh[3], sh[4], sh[5], sh[6], sh[7], sh[8]);
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = 0.886227 * c.L00 - 0.247708 * c.L20 + 0.743125 * c.L20 * n.z * n.z
         + 1.023328 * (c.L11 * n.x + c.L1m1 * n.y + c.L10 * n.z)
         + 0.858086 * c.L2m2 * n.x * n.y + 0.858086 * c.L2m1 * n.y * n.z
         + 0.858086 * c.L2m1 * n.x * n.z
         + 0.429043 * c.L22 * (n.x * n.x - n.y * n.y);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
