// expect: normal_vector @ vec3 n = normalize((mg * nv).xyz) * -1.0;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
vec3 lin(vec3 d, float w) { return w * (sh[3] * d.x + sh[1] * d.y + sh[2] * d.z); }
void main(void)
{
  vec3 n = normalize((mg * nv).xyz) * -1.0;
  vec3 e = lin(n, 1.023328) + 0.886227 * sh[0] - 0.247708 * sh[6] + 0.743125 * sh[6] * n.z * n.z
         + 0.858086 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z)
         + 0.429043 * sh[8] * (n.x * n.x - n.y * n.y);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
