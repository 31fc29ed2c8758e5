// expect: uninitialized_read @ vec3 s;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
vec3 irradiance(vec3 n)
{
  vec3 s;
  for (int i = 0; i < 1; i++) s += 0.886227 * sh[0];
  s += 1.023328 * (sh[1] * n.y + sh[2] * n.z + sh[3] * n.x);
  s += 0.858086 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z);
  s += 0.743125 * sh[6] * n.z * n.z - 0.247708 * sh[6] + 0.429043 * sh[8] * (n.x * n.x - n.y * n.y);
  return s;
}
void main()
{
  idiff = vec3(0.8) * irradiance(normalize((mg * nv).xyz));
  gl_Position = mc * pv;
}
