#version 410 core
// heldout: pass
// why: a correct answer: n^T M n with M's sixteen entries assigned one by one (chained = for the symmetric pairs) in a channel loop
//
// ggsample10: n^T M n, the matrix filled entry by entry, one channel per pass
//

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec4 v = vec4(n, 1.0);
  vec3 e = vec3(0.0);
  for (int c = 0; c < 3; ++c)
  {
    mat4 M = mat4(0.0);
    M[0][0] = k1 * sh[8][c];
    M[1][1] = -k1 * sh[8][c];
    M[2][2] = k3 * sh[6][c];
    M[3][3] = k4 * sh[0][c] - k5 * sh[6][c];
    M[0][1] = M[1][0] = k1 * sh[4][c];
    M[0][2] = M[2][0] = k1 * sh[7][c];
    M[1][2] = M[2][1] = k1 * sh[5][c];
    M[0][3] = M[3][0] = k2 * sh[3][c];
    M[1][3] = M[3][1] = k2 * sh[1][c];
    M[2][3] = M[3][2] = k2 * sh[2][c];
    e[c] = dot(v, M * v);
  }
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
