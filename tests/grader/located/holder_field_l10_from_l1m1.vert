// expect: term_mismatch @ s.L10 = sh[1];
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
struct Radiance { vec3 L00; vec3 L1m1; vec3 L10; vec3 L11; vec3 L2m2; vec3 L2m1; vec3 L20; vec3 L21; vec3 L22; };
void main(void)
{
  Radiance s;
  s.L00 = sh[0];
  s.L1m1 = sh[1];
  s.L10 = sh[1];
  s.L11 = sh[3];
  s.L2m2 = sh[4];
  s.L2m1 = sh[5];
  s.L20 = sh[6];
  s.L21 = sh[7];
  s.L22 = sh[8];
  vec3 n = normalize((mg * nv).xyz);
  vec3 t0 = 0.886227 * s.L00 - 0.247708 * s.L20;
  vec3 t1 = 1.023328 * (s.L11 * n.x + s.L1m1 * n.y + s.L10 * n.z);
  vec3 t2 = 0.858086 * (s.L2m2 * n.x * n.y + s.L2m1 * n.y * n.z + s.L21 * n.x * n.z);
  vec3 t3 = 0.743125 * s.L20 * n.z * n.z + 0.429043 * s.L22 * (n.x * n.x - n.y * n.y);
  idiff = kdiff * (t0 + t1 + t2 + t3);
  gl_Position = mc * pv;
}
