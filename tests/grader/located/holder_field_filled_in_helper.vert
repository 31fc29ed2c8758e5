// expect: term_mismatch @ s.L1m1 = sh[3];
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
struct Coefs { vec3 L00; vec3 L1m1; vec3 L10; vec3 L11; };
Coefs low()
{
  Coefs s;
  s.L00 = sh[0];
  s.L1m1 = sh[3];
  s.L10 = sh[2];
  s.L11 = sh[3];
  return s;
}
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  Coefs c = low();
  vec3 e = 0.886227 * c.L00 + 1.023328 * (c.L11 * n.x + c.L1m1 * n.y + c.L10 * n.z)
         + 0.858086 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z)
         + 0.743125 * sh[6] * n.z * n.z - 0.247708 * sh[6] + 0.429043 * sh[8] * (n.x * n.x - n.y * n.y);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
