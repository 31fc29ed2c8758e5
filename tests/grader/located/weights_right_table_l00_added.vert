// expect: term_mismatch @ vec3 acc = 0.886227 * sh[0];
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
const float A[9] = float[9](0.886227, 1.023328, 1.023328, 1.023328, 0.858086, 0.858086, 0.743125, 0.858086, 0.429043);
vec3 irradiance(vec3 n)
{
  float Y[9] = float[9](1.0, n.y, n.z, n.x, n.x * n.y, n.y * n.z, n.z * n.z, n.x * n.z, n.x * n.x - n.y * n.y);
  vec3 acc = 0.886227 * sh[0];
  for (int i = 0; i < 9; ++i) acc += A[i] * Y[i] * sh[i];
  return acc - 0.247708 * sh[6];
}
void main(void)
{
  idiff = kdiff * irradiance(normalize((mg * nv).xyz));
  gl_Position = mc * pv;
}
