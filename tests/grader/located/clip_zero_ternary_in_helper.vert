// expect: clamped @ return v < 0.0 ? 0.0 : v;
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
float positive(float v)
{
  return v < 0.0 ? 0.0 : v;
}
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 E = 0.886227 * sh[0] - 0.247708 * sh[6] + 0.743125 * sh[6] * n.z * n.z
         + 1.023328 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z)
         + 0.858086 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
         + 0.429043 * sh[8] * (n.x * n.x - n.y * n.y);
  idiff = kdiff * vec3(positive(E.r), positive(E.g), positive(E.b));
  gl_Position = mc * pv;
}
