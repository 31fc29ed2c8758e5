// expect: term_mismatch @ b.L20 = sh[7];
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
struct Band2 { vec3 L2m2; vec3 L2m1; vec3 L20; vec3 L21; vec3 L22; };
vec3 second(Band2 b, vec3 n)
{
  vec3 r = k1 * b.L22 * (n.x * n.x - n.y * n.y);
  r += k3 * b.L20 * n.z * n.z - k5 * b.L20;
  r += 2.0 * k1 * (b.L2m2 * n.x * n.y + b.L21 * n.x * n.z + b.L2m1 * n.y * n.z);
  return r;
}
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  Band2 b;
  b.L2m2 = sh[4];
  b.L2m1 = sh[5];
  b.L20 = sh[7];
  b.L21 = sh[7];
  b.L22 = sh[8];
  vec3 e = k4 * sh[0] + 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z) + second(b, n);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
