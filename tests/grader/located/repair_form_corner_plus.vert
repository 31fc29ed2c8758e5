// expect: term_mismatch @ c4 * a0 + c5 * a6
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8);
const float c1 = 0.429043;
const float c2 = 0.511664;
const float c3 = 0.743125;
const float c4 = 0.886227;
const float c5 = 0.247708;

mat4 formOf(int c)
{
  float a0 = sh[0][c], a1 = sh[1][c], a2 = sh[2][c];
  float a3 = sh[3][c], a4 = sh[4][c], a5 = sh[5][c];
  float a6 = sh[6][c], a7 = sh[7][c], a8 = sh[8][c];
  return mat4(
    c1 * a8,  c1 * a4, c1 * a7,  c2 * a3,
    c1 * a4, -c1 * a8, c1 * a5,  c2 * a1,
    c1 * a7,  c1 * a5, c3 * a6,  c2 * a2,
    c2 * a3,  c2 * a1, c2 * a2,  c4 * a0 + c5 * a6);
}

void main(void)
{
  vec4 m = vec4(normalize((mg * nv).xyz), 1.0);
  vec3 e;
  e.r = dot(m, formOf(0) * m);
  e.g = dot(m, formOf(1) * m);
  e.b = dot(m, formOf(2) * m);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
