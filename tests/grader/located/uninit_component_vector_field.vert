// expect: uninitialized_read @ vec3 m;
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
  vec3 unit = normalize((mg * nv).xyz);
  vec3 m;
  m.x = unit.x;
  m.y = unit.y;
  vec3 e = 0.886227 * sh[0] - 0.247708 * sh[6] + 0.743125 * sh[6] * m.z * m.z;
  e += 1.023328 * (sh[1] * m.y + sh[2] * m.z + sh[3] * m.x);
  e += 0.858086 * (sh[4] * m.x * m.y + sh[5] * m.y * m.z + sh[7] * m.x * m.z);
  e += 0.429043 * sh[8] * (m.x * m.x - m.y * m.y);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
