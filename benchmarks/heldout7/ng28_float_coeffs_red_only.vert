#version 410 core
// heldout: fail channel_mismatch
// line: ].r;
// debatable: every coefficient is read through .r; any of the nine lines is accepted (the fix also turns the floats into vec3)
// why: the coefficients taken as floats from the red channel only; green and blue copy red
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
  float L00 = sh[0].r;
  float L1m1 = sh[1].r;
  float L10 = sh[2].r;
  float L11 = sh[3].r;
  float L2m2 = sh[4].r;
  float L2m1 = sh[5].r;
  float L20 = sh[6].r;
  float L21 = sh[7].r;
  float L22 = sh[8].r;

  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  float E = 0.429043 * L22 * (x * x - y * y) + 0.743125 * L20 * z * z + 0.886227 * L00 - 0.247708 * L20
          + 2.0 * 0.429043 * (L2m2 * x * y + L21 * x * z + L2m1 * y * z)
          + 2.0 * 0.511664 * (L11 * x + L1m1 * y + L10 * z);

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
