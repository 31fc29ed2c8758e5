// expect: term_mismatch @ float x2 = x + x;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8);

vec3 shade(vec3 w)
{
  float x = w.x, y = w.y, z = w.z;
  float x2 = x + x;
  float y2 = y * y;
  float z2 = z * z;
  return 0.429043 * sh[8] * (x2 - y2) + 0.743125 * sh[6] * z2 + 0.886227 * sh[0] - 0.247708 * sh[6]
       + 0.858086 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
       + 1.023328 * (sh[3] * x + sh[1] * y + sh[2] * z);
}

void main(void)
{
  idiff = kdiff * shade(normalize((mg * nv).xyz));
  gl_Position = mc * pv;
}
