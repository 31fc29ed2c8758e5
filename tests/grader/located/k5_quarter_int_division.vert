// expect: term_mismatch @ float k5 = 0.990832 * (1 / 4);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

vec3 band2(vec3 d)
{
  float k1 = 0.429043;
  float k3 = 0.743125;
  float k5 = 0.990832 * (1 / 4);
  return k1 * sh[8] * (d.x * d.x - d.y * d.y)
       + k3 * sh[6] * d.z * d.z
       - k5 * sh[6]
       + 2.0 * k1 * (sh[4] * d.x * d.y + sh[7] * d.x * d.z + sh[5] * d.y * d.z);
}

void main(void)
{
  vec3 d = normalize((mg * nv).xyz);
  vec3 band01 = 0.886227 * sh[0] + 1.023328 * (sh[3] * d.x + sh[1] * d.y + sh[2] * d.z);
  idiff = vec3(0.8) * (band01 + band2(d));
  gl_Position = mc * pv;
}
