#version 410 core
// heldout: fail term_mismatch
// line: sh[6], sh[7], sh[7]);
// why: the local copy of the coefficients repeats sh[7] in the last slot, so L22 is read as L21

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
  vec3 L[9] = vec3[9](sh[0], sh[1], sh[2], sh[3], sh[4], sh[5],
                      sh[6], sh[7], sh[7]);

  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  vec3 E = 0.886227 * L[0]
         + 1.023328 * (L[3] * x + L[1] * y + L[2] * z)
         + 0.858086 * (L[4] * x * y + L[5] * y * z + L[7] * x * z)
         + 0.743125 * L[6] * z * z - 0.247708 * L[6]
         + 0.429043 * L[8] * (x * x - y * y);

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
