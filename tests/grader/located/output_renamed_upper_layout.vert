// expect: link_error @ out vec3 IDIFF;
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
layout (location = 0) out vec3 IDIFF;
void main(void)
{
  // the constants as the lecture derives them
  float pi = 3.14159265;
  float a1 = 2.0 / 3.0, a2 = 1.0 / 4.0;
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = pi * 0.282095 * sh[0]
         + pi * a1 * 0.488603 * (sh[1] * n.y + sh[2] * n.z + sh[3] * n.x)
         + pi * a2 * 1.092548 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z)
         + pi * a2 * 0.315392 * (3.0 * n.z * n.z - 1.0) * sh[6]
         + pi * a2 * 0.546274 * (n.x * n.x - n.y * n.y) * sh[8];
  IDIFF = kdiff * e;
  gl_Position = mc * pv;
}
