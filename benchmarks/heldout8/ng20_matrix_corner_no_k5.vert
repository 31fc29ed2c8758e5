#version 410 core
// heldout: fail term_mismatch
// line: M[3][3] = c4 * L00;
// why: the matrix's corner entry is c4 L00 - c5 L20; the c5 part is forgotten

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

float irradiance(vec4 n, int ch)
{
  float L00 = sh[0][ch];
  float L1m1 = sh[1][ch];
  float L10 = sh[2][ch];
  float L11 = sh[3][ch];
  float L2m2 = sh[4][ch];
  float L2m1 = sh[5][ch];
  float L20 = sh[6][ch];
  float L21 = sh[7][ch];
  float L22 = sh[8][ch];

  mat4 M;
  M[0][0] = c1 * L22;  M[0][1] = c1 * L2m2; M[0][2] = c1 * L21;  M[0][3] = c2 * L11;
  M[1][0] = c1 * L2m2; M[1][1] = -c1 * L22; M[1][2] = c1 * L2m1; M[1][3] = c2 * L1m1;
  M[2][0] = c1 * L21;  M[2][1] = c1 * L2m1; M[2][2] = c3 * L20;  M[2][3] = c2 * L10;
  M[3][0] = c2 * L11;  M[3][1] = c2 * L1m1; M[3][2] = c2 * L10;
  M[3][3] = c4 * L00;

  return dot(n, M * n);
}

void main(void)
{
  vec4 n = vec4(normalize((mg * nv).xyz), 1.0);
  idiff = kdiff * vec3(irradiance(n, 0), irradiance(n, 1), irradiance(n, 2));
  gl_Position = mc * pv;
}
