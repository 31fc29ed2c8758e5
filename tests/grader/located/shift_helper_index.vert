// expect: term_mismatch @ return sh[i + 1];
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
vec3 L(int i)
{
  return sh[i + 1];
}
void main()
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = 0.886227 * L(0) + 1.023328 * (L(1) * n.y + L(2) * n.z + L(3) * n.x)
         + 0.858086 * (L(4) * n.x * n.y + L(5) * n.y * n.z + L(7) * n.x * n.z)
         + 0.743125 * L(6) * n.z * n.z - 0.247708 * L(6) + 0.429043 * L(8) * (n.x * n.x - n.y * n.y);
  idiff = vec3(0.8) * e;
  gl_Position = mc * pv;
}
