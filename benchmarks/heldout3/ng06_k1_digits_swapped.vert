#version 410 core
// heldout: fail term_mismatch
// line: #define K1 0.492043
// why: two digits of k1 typed in the wrong order (0.492043 for 0.429043) in its macro; every L2 term but L20 is about 15 % too strong.

#define K1 0.492043
#define K2 0.511664
#define K3 0.743125
#define K4 0.886227
#define K5 0.247708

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
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = K1 * sh[8] * (n.x * n.x - n.y * n.y)
         + K3 * sh[6] * n.z * n.z
         + K4 * sh[0]
         - K5 * sh[6]
         + 2.0 * K1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
         + 2.0 * K2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
