// expect: term_mismatch @ total = band2;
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
  vec3 nn = normalize((mg * nv).xyz);
  vec3 band0 = 0.886227 * sh[0] - 0.247708 * sh[6];
  vec3 band1 = 1.023328 * (sh[1] * nn.y + sh[2] * nn.z + sh[3] * nn.x);
  vec3 band2 = 0.429043 * sh[8] * (nn.x * nn.x - nn.y * nn.y) + 0.743125 * sh[6] * nn.z * nn.z
             + 0.858086 * (sh[4] * nn.x * nn.y + sh[7] * nn.x * nn.z + sh[5] * nn.y * nn.z);
  vec3 total = band0;
  total += band1;
  total = band2;
  idiff = kdiff * total;
  gl_Position = mc * pv;
}
