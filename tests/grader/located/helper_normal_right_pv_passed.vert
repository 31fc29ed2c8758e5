// expect: normal_vector @ vec3 n = eyeNormal(pv);
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
vec3 eyeNormal(vec4 v)
{
  return normalize((mg * v).xyz);
}
void main(void)
{
  vec3 n = eyeNormal(pv);
  vec3 e = 0.886227 * sh[0] + 1.023328 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z)
         + 0.858086 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
         + 0.429043 * sh[8] * (n.x * n.x - n.y * n.y) + 0.743125 * sh[6] * n.z * n.z - 0.247708 * sh[6];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
