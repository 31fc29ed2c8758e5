#version 410 core
// heldout: fail channel_mismatch
// line: sh[2].rbg,
// why: the struct of coefficients is filled with L10's green and blue exchanged (.rbg typed for .rgb)

struct SHCoeffs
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

vec3 irradiance(SHCoeffs c, vec3 n)
{
  return 0.429043 * c.L22 * (n.x * n.x - n.y * n.y) + 0.743125 * c.L20 * n.z * n.z
       + 0.886227 * c.L00 - 0.247708 * c.L20
       + 2.0 * 0.429043 * (c.L2m2 * n.x * n.y + c.L21 * n.x * n.z + c.L2m1 * n.y * n.z)
       + 2.0 * 0.511664 * (c.L11 * n.x + c.L1m1 * n.y + c.L10 * n.z);
}

void main(void)
{
  SHCoeffs c = SHCoeffs(sh[0].rgb,
                        sh[1].rgb,
                        sh[2].rbg,
                        sh[3].rgb,
                        sh[4].rgb,
                        sh[5].rgb,
                        sh[6].rgb,
                        sh[7].rgb,
                        sh[8].rgb);
  vec3 n = normalize((mg * nv).xyz);
  idiff = kdiff * irradiance(c, n);
  gl_Position = mc * pv;
}
