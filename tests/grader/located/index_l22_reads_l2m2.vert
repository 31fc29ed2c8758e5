// expect: term_mismatch @ K1 * sh[4] * (n.x * n.x - n.y * n.y)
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
const vec3 kdiff = vec3(0.8);
vec3 irr(vec3 n)
{
  // L22 の項
  return K4 * sh[0] + 2.0 * K2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z)
       + 2.0 * K1 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z)
       + K3 * sh[6] * n.z * n.z - K5 * sh[6]
       + K1 * sh[4] * (n.x * n.x - n.y * n.y);
}
void main()
{
  idiff = kdiff * irr(normalize((mg * nv).xyz));
  gl_Position = mc * pv;
}
