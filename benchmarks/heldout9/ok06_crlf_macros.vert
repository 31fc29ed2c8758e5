#version 410 core
// heldout: pass
// why: macros C1..C5 and L-names as macros, CRLF line ends (Windows editor)

#define C1 0.429043
#define C2 0.511664
#define C3 0.743125
#define C4 0.886227
#define C5 0.247708

#define L00  sh[0]
#define L1m1 sh[1]
#define L10  sh[2]
#define L11  sh[3]
#define L2m2 sh[4]
#define L2m1 sh[5]
#define L20  sh[6]
#define L21  sh[7]
#define L22  sh[8]

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x;
  float y = n.y;
  float z = n.z;
  vec3 E = C1 * L22 * (x * x - y * y) + C3 * L20 * z * z + C4 * L00 - C5 * L20
         + 2.0 * C1 * (L2m2 * x * y + L21 * x * z + L2m1 * y * z)
         + 2.0 * C2 * (L11 * x + L1m1 * y + L10 * z);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
