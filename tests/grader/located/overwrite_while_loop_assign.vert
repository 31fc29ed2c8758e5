// expect: term_mismatch @ acc = coef[k] * sh[k];
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
void main(void)
{
  vec3 v = normalize((mg * nv).xyz);
  float coef[9];
  coef[0] = 0.886227;
  coef[1] = 1.023328 * v.y;
  coef[2] = 1.023328 * v.z;
  coef[3] = 1.023328 * v.x;
  coef[4] = 0.858086 * v.x * v.y;
  coef[5] = 0.858086 * v.y * v.z;
  coef[6] = 0.743125 * v.z * v.z - 0.247708;
  coef[7] = 0.858086 * v.x * v.z;
  coef[8] = 0.429043 * (v.x * v.x - v.y * v.y);
  vec3 acc = vec3(0.0);
  int k = 0;
  while (k < 9)
  {
    acc = coef[k] * sh[k];
    k++;
  }
  idiff = kdiff * acc;
  gl_Position = mc * pv;
}
