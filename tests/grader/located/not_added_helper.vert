// expect: term_mismatch @ vec3 second = bandTwo(n);
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
vec3 bandTwo(vec3 v)
{
  return 0.858086 * (sh[4] * v.x * v.y + sh[5] * v.y * v.z + sh[7] * v.x * v.z)
       + 0.743125 * sh[6] * v.z * v.z - 0.247708 * sh[6]
       + 0.429043 * sh[8] * (v.x * v.x - v.y * v.y);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 first = 0.886227 * sh[0] + 1.023328 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  vec3 second = bandTwo(n);
  idiff = kdiff * first;
  gl_Position = mc * pv;
}
