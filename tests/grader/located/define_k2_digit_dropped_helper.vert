// expect: term_mismatch @ #define C2 0.151664
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

#define C1 0.429043
#define C2 0.151664
#define C3 0.743125
#define C4 0.886227
#define C5 0.247708

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

vec3 linear_part(vec3 v)
{
  return 2.0 * C2 * (sh[3] * v.x + sh[1] * v.y + sh[2] * v.z);
}

vec3 quadratic_part(vec3 v)
{
  return C1 * sh[8] * (v.x * v.x - v.y * v.y) + C3 * sh[6] * v.z * v.z - C5 * sh[6]
       + 2.0 * C1 * (sh[4] * v.x * v.y + sh[7] * v.x * v.z + sh[5] * v.y * v.z);
}

void main(void)
{
  vec3 v = normalize((mg * nv).xyz);
  idiff = kdiff * (C4 * sh[0] + linear_part(v) + quadratic_part(v));
  gl_Position = mc * pv;
}
