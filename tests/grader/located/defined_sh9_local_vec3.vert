// expect: uses_sh9 @ vec3 c22 = sh[9];
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8);

vec3 irradiance(vec3 n)
{
  vec3 c0 = sh[0];
  vec3 c22 = sh[9];
  vec3 quad = 0.429043 * c22 * (n.x * n.x - n.y * n.y) + 0.743125 * sh[6] * n.z * n.z
            + 0.858086 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);
  vec3 lin = 1.023328 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  return quad + lin + 0.886227 * c0 - 0.247708 * sh[6];
}

void main(void)
{
  idiff = kdiff * irradiance(normalize((mg * nv).xyz));
  gl_Position = mc * pv;
}
