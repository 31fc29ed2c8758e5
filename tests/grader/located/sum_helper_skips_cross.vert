// expect: term_mismatch @ return c + lin + sq;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

vec3 shade(vec3 v)
{
  vec3 c = 0.886227 * sh[0] - 0.247708 * sh[6];
  vec3 lin = 1.023328 * (sh[1] * v.y + sh[2] * v.z + sh[3] * v.x);
  vec3 sq = 0.743125 * sh[6] * v.z * v.z + 0.429043 * sh[8] * (v.x * v.x - v.y * v.y);
  vec3 mix = 0.858086 * (sh[4] * v.x * v.y + sh[5] * v.y * v.z + sh[7] * v.x * v.z);
  return c + lin + sq;
}

void main()
{
  idiff = vec3(0.8) * shade(normalize((mg * nv).xyz));
  gl_Position = mc * pv;
}
