// expect: term_mismatch @ e += 0.743125 * sh[6] * n.z * n.z - 0.247708 * sh[6]; || e += 0.858086 * (sh[4] * n.x * n.y
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float w[4] = float[4](0.886227, 1.023328, 1.023328, 1.023328);
  float b[4] = float[4](1.0, n.y, n.z, n.x);
  vec3 e = vec3(0.0);
  for (int i = 0; i < 4; ++i)
    e += w[i] * b[i] * sh[i];
  e += 0.858086 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z);
  e += 0.743125 * sh[6] * n.z * n.z - 0.247708 * sh[6];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
