// expect: term_mismatch @ sum += c[j] * p[j] * sh[j - 1];
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;
void main(void)
{
  vec3 u = normalize((mg * nv).xyz);
  float c[9] = float[9](c4, 2.0 * c2, 2.0 * c2, 2.0 * c2, 2.0 * c1, 2.0 * c1, c3, 2.0 * c1, c1);
  float p[9] = float[9](1.0, u.y, u.z, u.x, u.x * u.y, u.y * u.z, u.z * u.z, u.x * u.z, u.x * u.x - u.y * u.y);
  vec3 sum = c4 * sh[0] - c5 * sh[6];
  for (int j = 1; j < 9; ++j)
    sum += c[j] * p[j] * sh[j - 1];
  idiff = kdiff * sum;
  gl_Position = mc * pv;
}
