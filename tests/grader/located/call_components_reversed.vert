// expect: normal_vector @ vec3 c = basis9(nn.z, nn.y, nn.x);
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
vec3 basis9(float a, float b, float c)
{
  return 0.886227 * sh[0] - 0.247708 * sh[6]
       + 1.023328 * (sh[1] * b + sh[2] * c + sh[3] * a)
       + 0.858086 * (sh[4] * a * b + sh[5] * b * c + sh[7] * a * c)
       + 0.743125 * sh[6] * c * c + 0.429043 * sh[8] * (a * a - b * b);
}
void main(void)
{
  vec3 nn = normalize((mg * nv).xyz);
  vec3 c = basis9(nn.z, nn.y, nn.x);
  idiff = kdiff * c;
  gl_Position = mc * pv;
}
