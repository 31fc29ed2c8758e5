// expect: term_mismatch @ b.yz = n.x * n.y;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
struct Basis { float xy; float yz; float xz; float zz; float d; };
Basis basis(vec3 n)
{
  Basis b;
  b.xy = n.x * n.y;
  b.yz = n.x * n.y;
  b.xz = n.x * n.z;
  b.zz = n.z * n.z;
  b.d = n.x * n.x - n.y * n.y;
  return b;
}
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  Basis b = basis(n);
  vec3 e = 0.886227 * sh[0] - 0.247708 * sh[6] + 0.743125 * sh[6] * b.zz;
  e += 1.023328 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  e += 0.858086 * (sh[4] * b.xy + sh[5] * b.yz + sh[7] * b.xz);
  e += 0.429043 * sh[8] * b.d;
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
