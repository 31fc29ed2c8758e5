// expect: term_mismatch @ const float c1 = sqrt(15.0 / pi) * pi / 4.0;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
const float pi = 3.14159265;

vec3 band2(vec3 d)
{
  const float c1 = sqrt(15.0 / pi) * pi / 4.0;
  const float c3 = 0.743125;
  const float c5 = 0.247708;
  return c1 * sh[8] * (d.x * d.x - d.y * d.y) + c3 * sh[6] * d.z * d.z - c5 * sh[6]
       + 2.0 * c1 * (sh[4] * d.x * d.y + sh[7] * d.x * d.z + sh[5] * d.y * d.z);
}

void main(void)
{
  vec3 d = normalize((mg * nv).xyz);
  vec3 e = 0.886227 * sh[0] + 1.023328 * (sh[3] * d.x + sh[1] * d.y + sh[2] * d.z) + band2(d);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
