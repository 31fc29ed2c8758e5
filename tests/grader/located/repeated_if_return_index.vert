// expect: term_mismatch @ if (j == 2) return 1.023328 * d.x;
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
float ylm(int j, vec3 d)
{
  if (j == 0) return 0.886227;
  if (j == 1) return 1.023328 * d.y;
  if (j == 2) return 1.023328 * d.z;
  if (j == 2) return 1.023328 * d.x;
  if (j == 4) return 0.858086 * d.x * d.y;
  if (j == 5) return 0.858086 * d.y * d.z;
  if (j == 6) return 0.743125 * d.z * d.z - 0.247708;
  if (j == 7) return 0.858086 * d.x * d.z;
  return 0.429043 * (d.x * d.x - d.y * d.y);
}
void main(void)
{
  vec3 d = normalize((mg * nv).xyz);
  vec3 acc = vec3(0.0);
  for (int j = 0; j < 9; ++j)
    acc += ylm(j, d) * sh[j];
  idiff = kdiff * acc;
  gl_Position = mc * pv;
}
