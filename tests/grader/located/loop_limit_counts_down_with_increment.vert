// expect: loop_limit @ for (int band = 2; band >= 0; ++band)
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
  vec3 n = normalize((mg * nv).xyz);
  float b[9] = float[9](0.886227, 1.023328 * n.y, 1.023328 * n.z, 1.023328 * n.x,
                        0.858086 * n.x * n.y, 0.858086 * n.y * n.z, 0.743125 * n.z * n.z - 0.247708,
                        0.858086 * n.x * n.z, 0.429043 * (n.x * n.x - n.y * n.y));
  vec3 e = vec3(0.0);
  // from the highest band down
  for (int band = 2; band >= 0; ++band)
  {
    for (int m = -band; m <= band; m++)
    {
      int i = band * band + band + m;
      e += b[i] * sh[i];
    }
  }
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
