// expect: term_mismatch @ int slot[9] = int[9](1, 2, 3, 4, 5, 6, 7, 8, 9);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const int slot[9] = int[9](1, 2, 3, 4, 5, 6, 7, 8, 9);

vec3 coef(int k)
{
  return sh[slot[k]];
}

void main(void)
{
  vec3 w = normalize((mg * nv).xyz);
  vec3 e = 0.886227 * coef(0) - 0.247708 * coef(6) + 0.743125 * coef(6) * w.z * w.z
         + 1.023328 * (coef(1) * w.y + coef(2) * w.z + coef(3) * w.x)
         + 0.858086 * (coef(4) * w.x * w.y + coef(5) * w.y * w.z + coef(7) * w.x * w.z)
         + 0.429043 * coef(8) * (w.x * w.x - w.y * w.y);
  idiff = vec3(0.8) * e;
  gl_Position = mc * pv;
}
