#version 410 core
// heldout: fail scale
// line: idiff = e;
// why: kdiff left out: the output is 1.25 times the expected one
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
mat4 irradianceMatrix(int c)
{
  float L00  = sh[0][c];
  float L1m1 = sh[1][c];
  float L10  = sh[2][c];
  float L11  = sh[3][c];
  float L2m2 = sh[4][c];
  float L2m1 = sh[5][c];
  float L20  = sh[6][c];
  float L21  = sh[7][c];
  float L22  = sh[8][c];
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
  idiff = e;
  gl_Position = mc * pv;
}
