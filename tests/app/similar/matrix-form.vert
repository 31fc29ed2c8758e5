#version 410 core

// Irradiance as a quadratic form n^T M n of the homogeneous normal
// (Ramamoorthi & Hanrahan 2001, equation 12), one matrix per colour channel.

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

mat4 channelMatrix(int ch)
{
  const float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;
  float l00 = sh[0][ch];
  float l1m1 = sh[1][ch], l10 = sh[2][ch], l11 = sh[3][ch];
  float l2m2 = sh[4][ch], l2m1 = sh[5][ch], l20 = sh[6][ch], l21 = sh[7][ch], l22 = sh[8][ch];
  // symmetric, so column-major order does not matter
  return mat4(c1 * l22,  c1 * l2m2, c1 * l21,  c2 * l11,
              c1 * l2m2, -c1 * l22, c1 * l2m1, c2 * l1m1,
              c1 * l21,  c1 * l2m1, c3 * l20,  c2 * l10,
              c2 * l11,  c2 * l1m1, c2 * l10,  c4 * l00 - c5 * l20);
}

void main()
{
  vec4 h = vec4(normalize(mat3(mg) * nv.xyz), 1.0);
  vec3 e;
  for (int ch = 0; ch < 3; ++ch) e[ch] = dot(h, channelMatrix(ch) * h);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
