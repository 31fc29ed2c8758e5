// expect: term_mismatch @ vec3 sum = c0 + c2 + c1 + c2;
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
  vec3 q = normalize((mg * nv).xyz);
  vec3 c0 = 0.886227 * sh[0] - 0.247708 * sh[6];
  vec3 c1 = 1.023328 * (sh[1] * q.y + sh[2] * q.z + sh[3] * q.x);
  vec3 c2 = 0.429043 * sh[8] * (q.x * q.x - q.y * q.y) + 0.743125 * sh[6] * q.z * q.z
          + 0.858086 * (sh[4] * q.x * q.y + sh[7] * q.x * q.z + sh[5] * q.y * q.z);
  vec3 sum = c0 + c2 + c1 + c2;
  idiff = kdiff * sum;
  gl_Position = mc * pv;
}
