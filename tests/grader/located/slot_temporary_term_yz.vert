// expect: term_mismatch @ vec3 t7 = 0.858086 * sh[7] * n.y * n.z;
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
  vec3 t0 = 0.886227 * sh[0];
  vec3 t1 = 1.023328 * sh[1] * n.y;
  vec3 t2 = 1.023328 * sh[2] * n.z;
  vec3 t3 = 1.023328 * sh[3] * n.x;
  vec3 t4 = 0.858086 * sh[4] * n.x * n.y;
  vec3 t5 = 0.858086 * sh[5] * n.y * n.z;
  vec3 t6 = 0.743125 * sh[6] * n.z * n.z - 0.247708 * sh[6];
  vec3 t7 = 0.858086 * sh[7] * n.y * n.z;
  vec3 t8 = 0.429043 * sh[8] * (n.x * n.x - n.y * n.y);
  idiff = kdiff * (t0 + t1 + t2 + t3 + t4 + t5 + t6 + t7 + t8);
  gl_Position = mc * pv;
}
