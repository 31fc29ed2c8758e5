// expect: term_mismatch @ A[0] = vec4(a * Lxx, a * Lxy, a * Lxz, b * Ly);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

float form(vec4 q, float L0, float Ly, float Lz, float Lx, float Lxy, float Lyz, float Lzz, float Lxz, float Lxx)
{
  const float a = 0.429043, b = 0.511664, c = 0.886227, d = 0.247708, e = 0.743125;
  mat4 A;
  A[0] = vec4(a * Lxx, a * Lxy, a * Lxz, b * Ly);
  A[1] = vec4(a * Lxy, -a * Lxx, a * Lyz, b * Ly);
  A[2] = vec4(a * Lxz, a * Lyz, e * Lzz, b * Lz);
  A[3] = vec4(b * Lx, b * Ly, b * Lz, c * L0 - d * Lzz);
  return dot(q, A * q);
}

void main(void)
{
  vec4 q = vec4(normalize((mg * nv).xyz), 1.0);
  vec3 E;
  for (int i = 0; i < 3; i++)
    E[i] = form(q, sh[0][i], sh[1][i], sh[2][i], sh[3][i], sh[4][i], sh[5][i], sh[6][i], sh[7][i], sh[8][i]);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
