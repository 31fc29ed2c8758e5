// expect: scale @ idiff = kdiff * c;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8);
#define C1 0.429043
#define C2 0.511664
#define C3 0.743125
#define C4 0.886227
#define C5 0.247708
vec3 irradiance(vec3 n)
{
  return C4 * sh[0] + 2.0 * C2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z)
       + 2.0 * C1 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z)
       + C3 * sh[6] * n.z * n.z - C5 * sh[6] + C1 * sh[8] * (n.x * n.x - n.y * n.y);
}
void main()
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 c = kdiff * irradiance(n);   // 拡散反射
  idiff = kdiff * c;
  gl_Position = mc * pv;
}
