// expect: term_mismatch @ float z2 = z * y;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8);

vec3 irradiance(vec3 n)
{
  float x = n.x;
  float y = n.y;
  float z = n.z;
  float x2 = x * x;
  float y2 = y * y;
  float z2 = z * y;
  vec3 e = 0.886227 * sh[0] - 0.247708 * sh[6] + 0.743125 * sh[6] * z2;
  e += 1.023328 * (sh[1] * y + sh[2] * z + sh[3] * x);
  e += 0.858086 * (sh[4] * x * y + sh[5] * y * z + sh[7] * x * z);
  e += 0.429043 * sh[8] * (x2 - y2);
  return e;
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  idiff = kdiff * irradiance(n);
  gl_Position = mc * pv;
}
