// expect: term_mismatch @ const int which[9] = int[](0, 1, 1, 3, 4, 5, 6, 7, 8);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
const int which[9] = int[](0, 1, 1, 3, 4, 5, 6, 7, 8);

void main(void)
{
  vec3 v = normalize((mg * nv).xyz);
  float Y[9] = float[9](0.886227, 1.023328 * v.y, 1.023328 * v.z, 1.023328 * v.x,
                        0.858086 * v.x * v.y, 0.858086 * v.y * v.z, 0.743125 * v.z * v.z - 0.247708,
                        0.858086 * v.x * v.z, 0.429043 * (v.x * v.x - v.y * v.y));
  vec3 E = vec3(0.0);
  for (int n = 0; n < 9; n++)
  {
    E += Y[n] * sh[which[n]];
  }
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
