#version 410 core
// heldout: pass
// why: the coefficients copied into a struct, constants in another struct
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

struct SHCoeffs
{
  vec3 l00;
  vec3 l1m1, l10, l11;
  vec3 l2m2, l2m1, l20, l21, l22;
};

struct Konst
{
  float k1, k2, k3, k4, k5;
};

SHCoeffs load()
{
  SHCoeffs c;
  c.l00 = sh[0];
  c.l1m1 = sh[1];
  c.l10 = sh[2];
  c.l11 = sh[3];
  c.l2m2 = sh[4];
  c.l2m1 = sh[5];
  c.l20 = sh[6];
  c.l21 = sh[7];
  c.l22 = sh[8];
  return c;
}

vec3 irradiance(SHCoeffs c, Konst k, vec3 n)
{
  return k.k1 * c.l22 * (n.x * n.x - n.y * n.y)
       + k.k3 * c.l20 * n.z * n.z
       + k.k4 * c.l00
       - k.k5 * c.l20
       + 2.0 * k.k1 * (c.l2m2 * n.x * n.y + c.l21 * n.x * n.z + c.l2m1 * n.y * n.z)
       + 2.0 * k.k2 * (c.l11 * n.x + c.l1m1 * n.y + c.l10 * n.z);
}

void main(void)
{
  Konst k = Konst(0.429043, 0.511664, 0.743125, 0.886227, 0.247708);
  vec3 n = normalize((mg * nv).xyz);
  idiff = kdiff * irradiance(load(), k, n);
  gl_Position = mc * pv;
}
