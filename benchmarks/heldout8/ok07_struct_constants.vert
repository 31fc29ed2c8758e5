#version 410 core
// heldout: pass
// why: the five constants in a struct, a helper that takes the struct

struct SHConst
{
  float c1;
  float c2;
  float c3;
  float c4;
  float c5;
};

const SHConst C = SHConst(0.429043, 0.511664, 0.743125, 0.886227, 0.247708);
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

vec3 irradiance(SHConst k, vec3 n)
{
  vec3 r = k.c4 * sh[0];
  r += 2.0 * k.c2 * sh[3] * n.x;
  r += 2.0 * k.c2 * sh[1] * n.y;
  r += 2.0 * k.c2 * sh[2] * n.z;
  r += 2.0 * k.c1 * sh[4] * n.x * n.y;
  r += 2.0 * k.c1 * sh[5] * n.y * n.z;
  r += 2.0 * k.c1 * sh[7] * n.x * n.z;
  r += k.c3 * sh[6] * n.z * n.z - k.c5 * sh[6];
  r += k.c1 * sh[8] * (n.x * n.x - n.y * n.y);
  return r;
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  idiff = kdiff * irradiance(C, n);
  gl_Position = mc * pv;
}
