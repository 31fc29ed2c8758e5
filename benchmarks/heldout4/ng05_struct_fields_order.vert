#version 410 core
// heldout: fail term_mismatch
// line: vec3 L11, L10, L1m1; | SH c = SH(sh[0]
// why: the struct lists band 1 as x, z, y (L11, L10, L1m1) but is built positionally from sh[0..8] in sh order, so L11 gets sh[1], L1m1 gets sh[3]: the x and y terms exchange coefficients
//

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

struct SH
{
  vec3 L00;
  vec3 L11, L10, L1m1;
  vec3 L2m2, L2m1, L20, L21, L22;
};

vec3 irradiance(SH c, vec3 n)
{
  float x = n.x, y = n.y, z = n.z;
  return k1 * c.L22 * (x * x - y * y) + k3 * c.L20 * z * z + k4 * c.L00 - k5 * c.L20
       + 2.0 * k1 * (c.L2m2 * x * y + c.L21 * x * z + c.L2m1 * y * z)
       + 2.0 * k2 * (c.L11 * x + c.L1m1 * y + c.L10 * z);
}

void main(void)
{
  SH c = SH(sh[0], sh[1], sh[2], sh[3], sh[4], sh[5], sh[6], sh[7], sh[8]);
  vec3 n = normalize((mg * nv).xyz);
  idiff = kdiff * irradiance(c, n);
  gl_Position = mc * pv;
}
