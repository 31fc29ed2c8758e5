// expect: pass
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
#define K1 0.429043
#define K2 0.511664
#define TERM(i, p) (sh[i] * (p))
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = 0.886227 * sh[0] - 0.247708 * sh[6]
         + 2.0 * K2 * (TERM(3, n.x) + TERM(1, n.y) + TERM(2, n.z))
         + 2.0 * K1 * (TERM(4, n.x * n.y) + TERM(5, n.y * n.z) + TERM(7, n.x * n.z))
         + 0.743125 * TERM(6, n.z * n.z) + K1 * TERM(8, n.x * n.x - n.y * n.y);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
