// expect: pass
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
  float a = 0.429;
  float b = 0.512;
  float c = 0.743;
  float d = 0.886;
  float f = 0.248;
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = a * sh[8] * (n.x * n.x - n.y * n.y) + c * sh[6] * n.z * n.z + d * sh[0] - f * sh[6]
         + 2.0 * a * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
         + 2.0 * b * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
