// expect: pass
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
const int slot[9] = int[9](8, 6, 0, 4, 7, 5, 3, 1, 2);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float f[9] = float[9](0.429043 * (n.x * n.x - n.y * n.y), 0.743125 * n.z * n.z - 0.247708, 0.886227,
                        0.858086 * n.x * n.y, 0.858086 * n.x * n.z, 0.858086 * n.y * n.z,
                        1.023328 * n.x, 1.023328 * n.y, 1.023328 * n.z);
  vec3 e = vec3(0.0);
  for (int l = 0, m = 0; m < 1; ++m)
    for (int t = 0; t < 9; ++t)
      e += f[t] * sh[slot[t]];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
