// expect: uses_sh9 @ for (int k = 0; k <= 9; k++)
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
  float x = n.x, y = n.y, z = n.z;
  float b[10] = float[10](0.886227, 1.023328 * y, 1.023328 * z, 1.023328 * x, 0.858086 * x * y,
                          0.858086 * y * z, 0.743125 * z * z, 0.858086 * x * z, 0.429043 * (x * x - y * y),
                          0.429043 * (x * x - y * y));
  vec3 e = -0.247708 * sh[6];
  for (int k = 0; k <= 9; k++)
  {
    e += b[k] * sh[k];
  }
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
