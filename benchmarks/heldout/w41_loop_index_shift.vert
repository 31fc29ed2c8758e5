#version 410 core
// heldout: fail term_mismatch
// line: E.r += Y[i] * sh[i + 1].r; | E.g += Y[i] * sh[i + 1].g; | E.b += Y[i] * sh[i + 1].b;
// debatable: uses_sh9 fits as well (the last pass reads sh[9]); the shift is the cause
// why: every coefficient read one index too far

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main()
{
  vec3 N = normalize((mg * nv).xyz);
  float Y[9];
  Y[0] = 0.886227;
  Y[1] = 1.023328 * N.y;
  Y[2] = 1.023328 * N.z;
  Y[3] = 1.023328 * N.x;
  Y[4] = 0.858086 * N.x * N.y;
  Y[5] = 0.858086 * N.y * N.z;
  Y[6] = 0.743125 * N.z * N.z - 0.247708;
  Y[7] = 0.858086 * N.x * N.z;
  Y[8] = 0.429043 * (N.x * N.x - N.y * N.y);
  vec3 E = vec3(0.0);
  for (int i = 0; i < 9; i++)
  {
    E.r += Y[i] * sh[i + 1].r;
    E.g += Y[i] * sh[i + 1].g;
    E.b += Y[i] * sh[i + 1].b;
  }
  idiff = vec3(0.8) * E;
  gl_Position = mc * pv;
}
