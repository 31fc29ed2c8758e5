// expect: term_mismatch @ 0.247708 * sh[6] * (z * z - 1.0 / 3.0)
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
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 e = 0.886227 * sh[0];
  e += 1.023328 * (sh[3] * x + sh[1] * y + sh[2] * z);
  e += 0.858086 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z);
  e += 0.429043 * sh[8] * (x * x - y * y);
  e += 0.247708 * sh[6] * (z * z - 1.0 / 3.0);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
