// expect: pass
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8);
const int SRC[9] = int[9](0, 1, 2, 3, 4, 5, 6, 7, 8);
const float WEIGHT[9] = float[9](0.886227, 1.023328, 1.023328, 1.023328,
                                 0.858086, 0.858086, 0.743125, 0.858086, 0.429043);
const float K5 = 0.247708;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  float b[9] = float[9](1.0, y, z, x, x * y, y * z, z * z, x * z, x * x - y * y);
  vec3 e = -K5 * sh[6];
  for (int i = 0; i < 9; i++)
    e += WEIGHT[i] * b[i] * sh[SRC[i]];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
