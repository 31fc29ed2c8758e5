#version 410 core
// heldout: fail normal_vector
// line: vec3 n = normalize((mg * nv).xyw);
// why: a swizzle typo: .xyw instead of .xyz, so the normal's z is the w component, 1, before normalising.

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

#define K1 0.429043
#define K2 0.511664
#define K3 0.743125
#define K4 0.886227
#define K5 0.247708

void main(void)
{
  vec3 n = normalize((mg * nv).xyw);
  vec3 e = K4 * sh[0] - K5 * sh[6]
         + 2.0 * K2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z)
         + K1 * sh[8] * (n.x * n.x - n.y * n.y) + K3 * sh[6] * n.z * n.z
         + 2.0 * K1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
