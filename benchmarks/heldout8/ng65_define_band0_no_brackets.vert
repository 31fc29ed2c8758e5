#version 410 core
// heldout: fail term_mismatch
// line: #define BAND0 K4 * sh[0] - K5 * sh[6]
// why: the macro body has no brackets: kdiff * BAND0 multiplies only K4 L00 by kdiff, not the - K5 L20 part

#define K1 0.429043
#define K2 0.511664
#define K3 0.743125
#define K4 0.886227
#define K5 0.247708

#define BAND0 K4 * sh[0] - K5 * sh[6]
#define BAND1 (2.0 * K2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z))
#define BAND2 (K1 * sh[8] * (n.x * n.x - n.y * n.y) + K3 * sh[6] * n.z * n.z + 2.0 * K1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z))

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
  idiff = kdiff * BAND0 + kdiff * BAND1 + kdiff * BAND2;
  gl_Position = mc * pv;
}
