#version 410 core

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

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

void main(void)
{
  const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 e = k1 * L22 * (x * x - y * y) + k3 * L20 * z * z + k4 * L00 - k5 * L20
         + 2.0 * k1 * (L2m2 * x * y + L21 * x * z + L2m1 * y * z)
         + 2.0 * k2 * (L11 * x + L10 * y + L1m1 * z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
