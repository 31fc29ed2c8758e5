#version 410 core
// heldout: pass
// why: the paper's matrix form n^T M n, one mat4 built per channel by a helper

const float c1 = 0.429043;
const float c2 = 0.511664;
const float c3 = 0.743125;
const float c4 = 0.886227;
const float c5 = 0.247708;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

mat4 shMatrix(int ch)
{
  float L00 = sh[0][ch], L1m1 = sh[1][ch], L10 = sh[2][ch], L11 = sh[3][ch];
  float L2m2 = sh[4][ch], L2m1 = sh[5][ch], L20 = sh[6][ch], L21 = sh[7][ch], L22 = sh[8][ch];
  // symmetric, so row or column order does not matter
  return mat4(
    c1 * L22,  c1 * L2m2, c1 * L21,  c2 * L11,
    c1 * L2m2, -c1 * L22, c1 * L2m1, c2 * L1m1,
    c1 * L21,  c1 * L2m1, c3 * L20,  c2 * L10,
    c2 * L11,  c2 * L1m1, c2 * L10,  c4 * L00 - c5 * L20);
}

void main(void)
{
  vec4 n = vec4(normalize((mg * nv).xyz), 1.0);
  vec3 E;
  E.r = dot(n, shMatrix(0) * n);
  E.g = dot(n, shMatrix(1) * n);
  E.b = dot(n, shMatrix(2) * n);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
