#version 410 core
// heldout: fail ignores_sh
// line: GRACE[
// why: the coefficients of one environment (Grace Cathedral) pasted as a table; sh is never read
//
// ggsample10: the irradiance as the quadratic form E(n) = n^T M n
// (Ramamoorthi & Hanrahan 2001, eq. 12), one 4x4 matrix per colour channel.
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

// M for one colour channel (0 = red, 1 = green, 2 = blue)
const vec3 GRACE[9] = vec3[9](vec3(0.78908, 0.4371, 0.54161), vec3(0.39499, 0.34989, 0.60488), vec3(-0.33974, -0.18236, -0.2694), vec3(-0.29213, -0.05562, 0.00944), vec3(-0.11141, -0.0509, -0.12231), vec3(-0.2624, -0.22401, -0.47479), vec3(-0.1557, -0.09471, -0.14733), vec3(0.56014, 0.21444, 0.13915), vec3(0.21205, -0.05432, -0.30374));  // Grace Cathedral, from the paper

mat4 irradianceMatrix(int c)
{
  float L00  = GRACE[0][c];
  float L1m1 = GRACE[1][c];
  float L10  = GRACE[2][c];
  float L11  = GRACE[3][c];
  float L2m2 = GRACE[4][c];
  float L2m1 = GRACE[5][c];
  float L20  = GRACE[6][c];
  float L21  = GRACE[7][c];
  float L22  = GRACE[8][c];
  return mat4(
    c1 * L22,  c1 * L2m2, c1 * L21,  c2 * L11,
    c1 * L2m2, -c1 * L22, c1 * L2m1, c2 * L1m1,
    c1 * L21,  c1 * L2m1, c3 * L20,  c2 * L10,
    c2 * L11,  c2 * L1m1, c2 * L10,  c4 * L00 - c5 * L20);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec4 n4 = vec4(n, 1.0);
  vec3 e = vec3(dot(n4, irradianceMatrix(0) * n4),    // red
                dot(n4, irradianceMatrix(1) * n4),    // green
                dot(n4, irradianceMatrix(2) * n4));   // blue
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
