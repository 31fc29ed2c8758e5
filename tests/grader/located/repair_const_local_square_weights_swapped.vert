// expect: term_mismatch @ const vec2 wsq = vec2(0.743125, 0.429043);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x;
  float y = n.y;
  float z = n.z;
  const vec2 wsq = vec2(0.743125, 0.429043);   // weights of (x^2 - y^2) and z^2
  vec3 e = 0.886227 * sh[0] - 0.247708 * sh[6];
  e += 1.023328 * (sh[1] * y + sh[2] * z + sh[3] * x);
  e += 0.858086 * (sh[4] * x * y + sh[5] * y * z + sh[7] * x * z);
  e += wsq.x * sh[8] * (x * x - y * y) + wsq.y * sh[6] * z * z;
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
