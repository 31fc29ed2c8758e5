#version 410 core
// heldout: fail term_mismatch
// line: c1 * L21,  c1 * L2m1, c3 * L20,  0.0,
// why: n^T M n; M must be symmetric but the (z, w) entry was left 0, so the L10 term is halved

const float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

float quad(vec4 n, int c)
{
  float L00 = sh[0][c], L1m1 = sh[1][c], L10 = sh[2][c], L11 = sh[3][c];
  float L2m2 = sh[4][c], L2m1 = sh[5][c], L20 = sh[6][c], L21 = sh[7][c], L22 = sh[8][c];
  mat4 M = mat4(
    c1 * L22,  c1 * L2m2, c1 * L21,  c2 * L11,
    c1 * L2m2, -c1 * L22, c1 * L2m1, c2 * L1m1,
    c1 * L21,  c1 * L2m1, c3 * L20,  0.0,
    c2 * L11,  c2 * L1m1, c2 * L10,  c4 * L00 - c5 * L20);
  return dot(n, M * n);
}

void main(void)
{
  vec4 n = vec4(normalize((mg * nv).xyz), 1.0);
  idiff = kdiff * vec3(quad(n, 0), quad(n, 1), quad(n, 2));
  gl_Position = mc * pv;
}
