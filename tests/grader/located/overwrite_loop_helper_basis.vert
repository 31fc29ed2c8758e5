// expect: term_mismatch @ light = basis(m, d) * sh[m];
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
float basis(int i, vec3 d)
{
  if (i == 0) return 0.886227;
  if (i < 4) return 1.023328 * (i == 1 ? d.y : i == 2 ? d.z : d.x);
  if (i == 4) return 0.858086 * d.x * d.y;
  if (i == 5) return 0.858086 * d.y * d.z;
  if (i == 6) return 0.743125 * d.z * d.z - 0.247708;
  if (i == 7) return 0.858086 * d.x * d.z;
  return 0.429043 * (d.x * d.x - d.y * d.y);
}
void main(void)
{
  vec3 d = normalize((mg * nv).xyz);
  vec3 light = vec3(0.0);
  for (int m = 0; m < 9; ++m)
    light = basis(m, d) * sh[m];
  idiff = kdiff * light;
  gl_Position = mc * pv;
}
