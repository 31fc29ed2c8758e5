#version 410 core
// heldout: fail term_mismatch
// line: M[0] = vec4(c1 * L22, c1 * L2m1, c1 * L21, c2 * L11);
// why: the matrix form n^T M n with M filled column by column; in the first column the xy entry takes L2-1 instead of L2-2, so the xy term gets c1 (L2-2 + L2-1) instead of 2 c1 L2-2.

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

float channel(vec4 n, float L00, float L1m1, float L10, float L11,
              float L2m2, float L2m1, float L20, float L21, float L22)
{
  mat4 M;
  M[0] = vec4(c1 * L22, c1 * L2m1, c1 * L21, c2 * L11);
  M[1] = vec4(c1 * L2m2, -c1 * L22, c1 * L2m1, c2 * L1m1);
  M[2] = vec4(c1 * L21, c1 * L2m1, c3 * L20, c2 * L10);
  M[3] = vec4(c2 * L11, c2 * L1m1, c2 * L10, c4 * L00 - c5 * L20);
  return dot(n, M * n);
}

void main(void)
{
  vec4 n = vec4(normalize((mg * nv).xyz), 1.0);
  vec3 e;
  e.r = channel(n, sh[0].r, sh[1].r, sh[2].r, sh[3].r, sh[4].r, sh[5].r, sh[6].r, sh[7].r, sh[8].r);
  e.g = channel(n, sh[0].g, sh[1].g, sh[2].g, sh[3].g, sh[4].g, sh[5].g, sh[6].g, sh[7].g, sh[8].g);
  e.b = channel(n, sh[0].b, sh[1].b, sh[2].b, sh[3].b, sh[4].b, sh[5].b, sh[6].b, sh[7].b, sh[8].b);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
