// expect: term_mismatch @ mat3 Q = mat3(c1 * r22, c1 * r2m2, c1 * r2m2,
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
const float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;

float channel(vec3 n, int k)
{
  float r00 = sh[0][k], r1m1 = sh[1][k], r10 = sh[2][k], r11 = sh[3][k];
  float r2m2 = sh[4][k], r2m1 = sh[5][k], r20 = sh[6][k], r21 = sh[7][k], r22 = sh[8][k];
  mat3 Q = mat3(c1 * r22, c1 * r2m2, c1 * r2m2,
                c1 * r2m2, -c1 * r22, c1 * r2m1,
                c1 * r21, c1 * r2m1, c3 * r20);
  vec3 lin = 2.0 * c2 * vec3(r11, r1m1, r10);
  return dot(n, Q * n) + dot(lin, n) + c4 * r00 - c5 * r20;
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  idiff = kdiff * vec3(channel(n, 0), channel(n, 1), channel(n, 2));
  gl_Position = mc * pv;
}
