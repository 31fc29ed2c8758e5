// expect: term_mismatch @ const float c1 = 0.511664;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float c1 = 0.511664;
const float c2 = 0.511664;
const float c3 = 0.743125;
const float c4 = 0.886227;
const float c5 = 0.247708;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 e = c1 * sh[8] * (x * x - y * y) + c3 * sh[6] * z * z + c4 * sh[0] - c5 * sh[6]
         + 2.0 * 0.429043 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 2.0 * c2 * (sh[3] * x + sh[1] * y + sh[2] * z);
  idiff = vec3(0.8) * e;
  gl_Position = mc * pv;
}
