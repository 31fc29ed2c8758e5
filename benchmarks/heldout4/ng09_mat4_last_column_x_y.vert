#version 410 core
// heldout: fail term_mismatch
// line: vec4(c2 * L1m1, c2 * L11, c2 * L10
// why: the quadratic form n^T M n per channel; the last column has L1-1 and L11 in each other's place (x entry first), so M is no longer symmetric and x and y each get (L11 + L1-1) / 2 of the linear weight
//

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float c1 = 0.429043;
const float c2 = 0.511664;
const float c3 = 0.743125;
const float c4 = 0.886227;
const float c5 = 0.247708;

float channel(vec4 v, int c)
{
  float L00 = sh[0][c], L1m1 = sh[1][c], L10 = sh[2][c], L11 = sh[3][c];
  float L2m2 = sh[4][c], L2m1 = sh[5][c], L20 = sh[6][c], L21 = sh[7][c], L22 = sh[8][c];
  mat4 M = mat4(
    vec4(c1 * L22, c1 * L2m2, c1 * L21, c2 * L11),
    vec4(c1 * L2m2, -c1 * L22, c1 * L2m1, c2 * L1m1),
    vec4(c1 * L21, c1 * L2m1, c3 * L20, c2 * L10),
    vec4(c2 * L1m1, c2 * L11, c2 * L10, c4 * L00 - c5 * L20));
  return dot(v, M * v);
}

void main(void)
{
  vec4 v = vec4(normalize((mg * nv).xyz), 1.0);
  idiff = kdiff * vec3(channel(v, 0), channel(v, 1), channel(v, 2));
  gl_Position = mc * pv;
}
