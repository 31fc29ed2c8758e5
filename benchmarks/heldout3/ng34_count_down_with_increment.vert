#version 410 core
// heldout: fail loop_limit
// line: for (int i = 8; i >= 0; i++)
// why: a loop meant to count down from 8 to 0 steps with i++; i >= 0 stays true (until the integer overflows), so the loop does not end, and it reads sh far out of range meanwhile.

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float c[9] = float[9](k4, 2.0 * k2 * n.y, 2.0 * k2 * n.z, 2.0 * k2 * n.x,
                        2.0 * k1 * n.x * n.y, 2.0 * k1 * n.y * n.z, k3 * n.z * n.z,
                        2.0 * k1 * n.x * n.z, k1 * (n.x * n.x - n.y * n.y));
  vec3 e = -k5 * sh[6];
  for (int i = 8; i >= 0; i++)
    e += c[i] * sh[i];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
