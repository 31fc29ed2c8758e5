#version 410 core
// heldout: fail term_mismatch
// line: + 2.0 * K2 * (sh[3] * X + sh[2] * Z);
// why: the band-1 bracket lost its L1-1 y term

const vec3 kdiff = vec3(0.8, 0.8, 0.8);
#define K1 0.429043
#define K2 0.511664
#define K3 0.743125
#define K4 0.886227
#define K5 0.247708

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  vec3 N = normalize((mg * nv).xyz);
  float X = N.x, Y = N.y, Z = N.z;
  vec3 E = K1 * sh[8] * (X * X - Y * Y) + K3 * sh[6] * Z * Z + K4 * sh[0] - K5 * sh[6]
         + 2.0 * K1 * (sh[4] * X * Y + sh[7] * X * Z + sh[5] * Y * Z)
         + 2.0 * K2 * (sh[3] * X + sh[2] * Z);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
