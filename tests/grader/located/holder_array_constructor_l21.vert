// expect: term_mismatch @ sh[4], sh[5], sh[6], sh[4], sh[8]);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 L[9] = vec3[9](sh[0], sh[1], sh[2], sh[3],
                      sh[4], sh[5], sh[6], sh[4], sh[8]);
  vec3 e = 0.886227 * L[0] - 0.247708 * L[6] + 0.743125 * L[6] * n.z * n.z
         + 1.023328 * (L[3] * n.x + L[1] * n.y + L[2] * n.z)
         + 0.858086 * (L[4] * n.x * n.y + L[5] * n.y * n.z + L[7] * n.x * n.z)
         + 0.429043 * L[8] * (n.x * n.x - n.y * n.y);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
