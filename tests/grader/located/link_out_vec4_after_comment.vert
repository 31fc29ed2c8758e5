// expect: link_error @ smooth out vec4 idiff;
#version 410 core
/* out vec3 idiff; was the template's output:
   the alpha is kept as well */
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw, mc, mg;
uniform vec3 sh[10];
smooth out vec4 idiff;
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = 0.886227 * sh[0] - 0.247708 * sh[6]
         + 1.023328 * (sh[1] * n.y + sh[2] * n.z + sh[3] * n.x)
         + 0.858086 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z)
         + 0.743125 * sh[6] * n.z * n.z + 0.429043 * sh[8] * (n.x * n.x - n.y * n.y);
  idiff = vec4(kdiff * e, 1.0);
  gl_Position = mc * pv;
}
