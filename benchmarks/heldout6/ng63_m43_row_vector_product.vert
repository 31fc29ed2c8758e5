#version 410 core
// heldout: fail compile_error
// line: vec3 e = (w0 * b0) * L0
// why: vec4 * mat4x3 has no meaning (a row vector needs 3 components): does not compile
//
// ggsample10: coefficients as the columns of mat4x3, basis and weights in vec4s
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
  vec4 b0 = vec4(1.0, n.y, n.z, n.x);                            // L00 L1-1 L10 L11
  vec4 b1 = vec4(n.x * n.y, n.y * n.z, n.z * n.z, n.x * n.z);    // L2-2 L2-1 L20 L21
  float b2 = n.x * n.x - n.y * n.y;                              // L22
  const vec4 w0 = vec4(k4, 2.0 * k2, 2.0 * k2, 2.0 * k2);
  const vec4 w1 = vec4(2.0 * k1, 2.0 * k1, k3, 2.0 * k1);
  mat4x3 L0 = mat4x3(sh[0], sh[1], sh[2], sh[3]);
  mat4x3 L1 = mat4x3(sh[4], sh[5], sh[6], sh[7]);
  vec3 e = (w0 * b0) * L0 + (w1 * b1) * L1 + k1 * b2 * sh[8] - k5 * sh[6];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
