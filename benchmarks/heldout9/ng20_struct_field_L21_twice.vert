#version 410 core
// heldout: fail term_mismatch
// line: + c.L21 * y * z)
// why: struct of coefficients; the yz term uses the L21 field instead of L2m1 (L2-1 lost, L21 used twice)

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

struct SHCoeffs {
  vec3 L00, L1m1, L10, L11, L2m2, L2m1, L20, L21, L22;
};

void main(void)
{
  SHCoeffs c = SHCoeffs(sh[0], sh[1], sh[2], sh[3], sh[4], sh[5], sh[6], sh[7], sh[8]);
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 E = 0.429043 * c.L22 * (x * x - y * y) + 0.743125 * c.L20 * z * z
         + 0.886227 * c.L00 - 0.247708 * c.L20
         + 2.0 * 0.429043 * (c.L2m2 * x * y + c.L21 * x * z
                             + c.L21 * y * z)
         + 2.0 * 0.511664 * (c.L11 * x + c.L1m1 * y + c.L10 * z);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
