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
  float c1 = 0.429043, c2 = 0.511664, c4 = 0.886227, c5 = 0.247708;
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 a = c1 * sh[8] * (x * x - y * y);
  vec3 b = c5 * sh[6] * (3.0 * z * z - 1.0);
  vec3 c = c4 * sh[0];
  vec3 d = 2.0 * c1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z);
  vec3 f = 2.0 * c2 * (sh[3] * x + sh[1] * y + sh[2] * z);
  idiff = kdiff * (a + b + c + d + f);
  gl_Position = mc * pv;
}
