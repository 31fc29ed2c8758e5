#version 410 core
// heldout: fail term_mismatch
// line: float c5 = 0.427708;
// why: c5 typed with c1's first digits (0.427708 instead of 0.247708)

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  vec3 kd = vec3(0.8, 0.8, 0.8);
  float c1 = 0.429043;
  float c2 = 0.511664;
  float c3 = 0.743125;
  float c4 = 0.886227;
  float c5 = 0.427708;

  vec3 N = normalize((mg * nv).xyz);
  vec3 E = c4 * sh[0] + 2.0 * c2 * (sh[3] * N.x + sh[1] * N.y + sh[2] * N.z)
         + c3 * sh[6] * N.z * N.z - c5 * sh[6]
         + c1 * sh[8] * (N.x * N.x - N.y * N.y)
         + 2.0 * c1 * (sh[4] * N.x * N.y + sh[5] * N.y * N.z + sh[7] * N.x * N.z);
  idiff = kd * E;
  gl_Position = mc * pv;
}
