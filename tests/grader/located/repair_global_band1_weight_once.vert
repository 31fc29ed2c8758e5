// expect: term_mismatch @ const float A1 = 0.511664;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8);
const float A0 = 0.886227;          // k4
const float A1 = 0.511664;          // the weight of each band-1 term
const float A2 = 0.858086;          // 2 k1, the cross terms

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = A0 * sh[0] - 0.247708 * sh[6];
  e += A1 * sh[1] * n.y;
  e += A1 * sh[2] * n.z;
  e += A1 * sh[3] * n.x;
  e += A2 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z);
  e += 0.743125 * sh[6] * n.z * n.z + 0.429043 * sh[8] * (n.x * n.x - n.y * n.y);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
