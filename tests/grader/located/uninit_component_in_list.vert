// expect: uninitialized_read @ float x = w.x, y, z = w.z;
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
  vec3 w = normalize((mg * nv).xyz);
  float x = w.x, y, z = w.z;
  vec3 irr = 0.886227 * sh[0] - 0.247708 * sh[6] + 0.743125 * sh[6] * z * z
           + 1.023328 * (sh[1] * y + sh[2] * z + sh[3] * x)
           + 0.858086 * (sh[4] * x * y + sh[5] * y * z + sh[7] * x * z)
           + 0.429043 * sh[8] * (x * x - y * y);
  idiff = kdiff * irr;
  gl_Position = mc * pv;
}
