// expect: term_mismatch @ col += w[t] * b[t] * sh[next];
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
#define K1 0.429043
#define K2 0.511664
#define K3 0.743125
#define K4 0.886227
#define K5 0.247708
void main(void)
{
  vec3 q = normalize((mg * nv).xyz);
  float w[9] = float[9](K4, 2.0 * K2, 2.0 * K2, 2.0 * K2, 2.0 * K1, 2.0 * K1, K3, 2.0 * K1, K1);
  float b[9] = float[9](1.0, q.y, q.z, q.x, q.x * q.y, q.y * q.z, q.z * q.z, q.x * q.z, q.x * q.x - q.y * q.y);
  vec3 col = K4 * sh[0] - K5 * sh[6];
  for (int t = 1; t < 9; t++)
  {
    int next = t + 1;
    col += w[t] * b[t] * sh[next];
  }
  idiff = kdiff * col;
  gl_Position = mc * pv;
}
