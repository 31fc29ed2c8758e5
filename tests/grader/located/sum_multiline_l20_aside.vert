// expect: term_mismatch @ idiff = kd * (
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  const vec3 kd = vec3(0.8);
  vec3 N = normalize((mg * nv).xyz);
  float x = N.x, y = N.y, z = N.z;
  vec3 e0 = 0.886227 * sh[0] - 0.247708 * sh[6];
  vec3 e1 = 1.023328 * (sh[3] * x + sh[1] * y + sh[2] * z);
  vec3 e20 = 0.743125 * sh[6] * z * z;
  vec3 e2 = 0.858086 * (sh[4] * x * y + sh[5] * y * z + sh[7] * x * z)
          + 0.429043 * sh[8] * (x * x - y * y);
  idiff = kd * (
      e0 +
      e1 +
      e2);
  gl_Position = mc * pv;
}
