// expect: term_mismatch @ if (i == 7) return d.y * d.z;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
float basis(int i, vec3 d)
{
  if (i == 0) return 1.0;
  if (i == 1) return d.y;
  if (i == 2) return d.z;
  if (i == 3) return d.x;
  if (i == 4) return d.x * d.y;
  if (i == 5) return d.y * d.z;
  if (i == 6) return d.z * d.z;
  if (i == 7) return d.y * d.z;
  return d.x * d.x - d.y * d.y;
}
const float A[9] = float[9](0.886227, 1.023328, 1.023328, 1.023328, 0.858086, 0.858086, 0.743125, 0.858086, 0.429043);
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = vec3(0.0);
  for (int i = 0; i < 9; i++)
  {
    e += A[i] * basis(i, n) * sh[i];
  }
  e -= 0.247708 * sh[6];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
