#version 410 core
// heldout: pass
// why: the nine coefficients copied into a struct with the slide's names, the irradiance computed by a helper that takes the struct.

struct SHCoefficients
{
  vec3 L00;
  vec3 L1m1, L10, L11;
  vec3 L2m2, L2m1, L20, L21, L22;
};

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

SHCoefficients load()
{
  SHCoefficients c;
  c.L00  = sh[0];
  c.L1m1 = sh[1];
  c.L10  = sh[2];
  c.L11  = sh[3];
  c.L2m2 = sh[4];
  c.L2m1 = sh[5];
  c.L20  = sh[6];
  c.L21  = sh[7];
  c.L22  = sh[8];
  return c;
}

vec3 irradiance(SHCoefficients c, vec3 n)
{
  const float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;
  return c1 * c.L22 * (n.x * n.x - n.y * n.y)
       + c3 * c.L20 * n.z * n.z
       + c4 * c.L00
       - c5 * c.L20
       + 2.0 * c1 * (c.L2m2 * n.x * n.y + c.L21 * n.x * n.z + c.L2m1 * n.y * n.z)
       + 2.0 * c2 * (c.L11 * n.x + c.L1m1 * n.y + c.L10 * n.z);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  idiff = kdiff * irradiance(load(), n);
  gl_Position = mc * pv;
}
