#version 410 core
// heldout: pass
// why: Ramamoorthi & Hanrahan's matrix form E = n^T M n with n = (x, y, z, 1), one symmetric mat4 per colour channel built by a helper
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

// the irradiance matrix of one channel (GLSL matrices are given column by column; M is symmetric)
mat4 irradianceMatrix(int c)
{
  return mat4(
    c1 * sh[8][c],  c1 * sh[4][c], c1 * sh[7][c], c2 * sh[3][c],
    c1 * sh[4][c], -c1 * sh[8][c], c1 * sh[5][c], c2 * sh[1][c],
    c1 * sh[7][c],  c1 * sh[5][c], c3 * sh[6][c], c2 * sh[2][c],
    c2 * sh[3][c],  c2 * sh[1][c], c2 * sh[2][c], c4 * sh[0][c] - c5 * sh[6][c]);
}

void main(void)
{
  vec4 n = vec4(normalize((mg * nv).xyz), 1.0);
  vec3 e;
  e.r = dot(n, irradianceMatrix(0) * n);
  e.g = dot(n, irradianceMatrix(1) * n);
  e.b = dot(n, irradianceMatrix(2) * n);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
