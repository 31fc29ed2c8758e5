// expect: term_mismatch @ const float b = 1.023328;
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float a = 0.429043;
const float b = 1.023328;  // 2 k2
const float c = 0.743125;
const float d = 0.886227;
const float f = 0.247708;
float channel(vec4 v, int i)
{
  mat4 M = mat4(a * sh[8][i], a * sh[4][i], a * sh[7][i], b * sh[3][i],
                a * sh[4][i], -a * sh[8][i], a * sh[5][i], b * sh[1][i],
                a * sh[7][i], a * sh[5][i], c * sh[6][i], b * sh[2][i],
                b * sh[3][i], b * sh[1][i], b * sh[2][i], d * sh[0][i] - f * sh[6][i]);
  return dot(v, M * v);
}
void main(void)
{
  vec4 v = vec4(normalize((mg * nv).xyz), 1.0);
  idiff = kdiff * vec3(channel(v, 0), channel(v, 1), channel(v, 2));
  gl_Position = mc * pv;
}
