#version 410 core
// heldout: fail term_mismatch
// line: s.L1m1 = sh[2];
// why: filling the struct of named coefficients, L1-1 is read from sh[2] (L10); L10 is then used twice and L1-1 never.

struct SH
{
  vec3 L00;
  vec3 L1m1;
  vec3 L10;
  vec3 L11;
  vec3 L2m2;
  vec3 L2m1;
  vec3 L20;
  vec3 L21;
  vec3 L22;
};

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
  SH s;
  s.L00  = sh[0];
  s.L1m1 = sh[2];
  s.L10  = sh[2];
  s.L11  = sh[3];
  s.L2m2 = sh[4];
  s.L2m1 = sh[5];
  s.L20  = sh[6];
  s.L21  = sh[7];
  s.L22  = sh[8];

  const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 E = k1 * s.L22 * (x * x - y * y) + k3 * s.L20 * z * z + k4 * s.L00 - k5 * s.L20
         + 2.0 * k1 * (s.L2m2 * x * y + s.L21 * x * z + s.L2m1 * y * z)
         + 2.0 * k2 * (s.L11 * x + s.L1m1 * y + s.L10 * z);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
