#version 410 core
// heldout: pass
// why: a struct of the nine coefficients filled field by field, irradiance in a function of it

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

struct Light9
{
  vec3 L00;
  vec3 L1m1, L10, L11;
  vec3 L2m2, L2m1, L20, L21, L22;
};

vec3 irradiance(Light9 s, vec3 n)
{
  const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
  return k1 * s.L22 * (n.x * n.x - n.y * n.y) + k3 * s.L20 * n.z * n.z + k4 * s.L00 - k5 * s.L20
       + 2.0 * k1 * (s.L2m2 * n.x * n.y + s.L21 * n.x * n.z + s.L2m1 * n.y * n.z)
       + 2.0 * k2 * (s.L11 * n.x + s.L1m1 * n.y + s.L10 * n.z);
}

void main(void)
{
  Light9 s;
  s.L00 = sh[0];
  s.L1m1 = sh[1];
  s.L10 = sh[2];
  s.L11 = sh[3];
  s.L2m2 = sh[4];
  s.L2m1 = sh[5];
  s.L20 = sh[6];
  s.L21 = sh[7];
  s.L22 = sh[8];

  idiff = kdiff * irradiance(s, normalize((mg * nv).xyz));
  gl_Position = mc * pv;
}
