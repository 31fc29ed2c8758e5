#version 410 core
// heldout: fail term_mismatch
// line: c.L21  = sh[5];
// why: struct field L21 filled from sh[5] (L2-1)
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

struct Coeffs { vec3 L00, L1m1, L10, L11, L2m2, L2m1, L20, L21, L22; };

void main(void)
{
  Coeffs c;
  c.L00  = sh[0];
  c.L1m1 = sh[1];
  c.L10  = sh[2];
  c.L11  = sh[3];
  c.L2m2 = sh[4];
  c.L2m1 = sh[5];
  c.L20  = sh[6];
  c.L21  = sh[5];
  c.L22  = sh[8];
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = k1 * c.L22 * (n.x * n.x - n.y * n.y) + k3 * c.L20 * n.z * n.z + k4 * c.L00 - k5 * c.L20
         + 2.0 * k1 * (c.L2m2 * n.x * n.y + c.L21 * n.x * n.z + c.L2m1 * n.y * n.z)
         + 2.0 * k2 * (c.L11 * n.x + c.L1m1 * n.y + c.L10 * n.z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
