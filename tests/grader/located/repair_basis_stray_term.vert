// expect: term_mismatch @ float bxy = n.x * n.y + n.x * n.z;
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
  float bxy = n.x * n.y + n.x * n.z;
  float byz = n.y * n.z;
  float bxz = n.x * n.z;
  vec3 e = 0.886227 * sh[0] - 0.247708 * sh[6];
  e += 1.023328 * (sh[1] * n.y + sh[2] * n.z + sh[3] * n.x);
  e += 0.858086 * (sh[4] * bxy + sh[5] * byz + sh[7] * bxz);
  e += 0.743125 * sh[6] * n.z * n.z + 0.429043 * sh[8] * (n.x * n.x - n.y * n.y);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
