// expect: term_mismatch @ const float C[9] = float[9](C1, B, B, B, A, A, C3, A, C4);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
#define C1 0.429043
#define C3 0.743125
#define C4 0.886227
#define A (2.0 * 0.429043)
#define B (2.0 * 0.511664)
const float C[9] = float[9](C1, B, B, B, A, A, C3, A, C4);
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  float P[9] = float[9](1.0, y, z, x, x * y, y * z, z * z, x * z, x * x - y * y);
  vec3 e = vec3(0.0);
  for (int i = 0; i < 9; i++) e += C[i] * P[i] * sh[i];
  idiff = kdiff * (e - 0.247708 * sh[6]);
  gl_Position = mc * pv;
}
