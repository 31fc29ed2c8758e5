#version 410 core
// heldout: fail uses_sh9
// line: sh[7], sh[9]);
// why: the struct is filled from sh[0..7] and then sh[9] (the array has ten, so the last one was taken as L22)

struct Coeffs
{
  vec3 L00, L1m1, L10, L11, L2m2, L2m1, L20, L21, L22;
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
  Coeffs L = Coeffs(sh[0], sh[1], sh[2], sh[3], sh[4], sh[5], sh[6],
                    sh[7], sh[9]);

  vec3 n = normalize((mg * nv).xyz);
  vec3 E = 0.429043 * L.L22 * (n.x * n.x - n.y * n.y)
         + 0.743125 * L.L20 * n.z * n.z + 0.886227 * L.L00 - 0.247708 * L.L20
         + 0.858086 * (L.L2m2 * n.x * n.y + L.L21 * n.x * n.z + L.L2m1 * n.y * n.z)
         + 1.023328 * (L.L11 * n.x + L.L1m1 * n.y + L.L10 * n.z);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
