// expect: term_mismatch @ return K3 * sh[5] * z * z - K5 * sh[6];
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
#define K1 0.429043
#define K2 0.511664
#define K3 0.743125
#define K4 0.886227
#define K5 0.247708
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
// L20 の項（z² と定数）
vec3 l20(float z)
{
  return K3 * sh[5] * z * z - K5 * sh[6];
}
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 e = K4 * sh[0] + 2.0 * K2 * (sh[3] * x + sh[1] * y + sh[2] * z)
         + 2.0 * K1 * (sh[4] * x * y + sh[5] * y * z + sh[7] * x * z)
         + l20(z) + K1 * sh[8] * (x * x - y * y);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
