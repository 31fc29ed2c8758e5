#version 410 core
// heldout: fail compile_error
// line: float L00 = sh[0];
// why: a vec3 coefficient assigned to a float (the student thought of one channel)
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
  vec3 n = normalize((mg * nv).xyz);
  float L00 = sh[0];
  vec3 L1m1 = sh[1], L10 = sh[2], L11 = sh[3];
  vec3 L2m2 = sh[4], L2m1 = sh[5], L20 = sh[6], L21 = sh[7], L22 = sh[8];
  vec3 E = 0.429043 * L22 * (n.x * n.x - n.y * n.y) + 0.743125 * L20 * n.z * n.z
         + 0.886227 * L00 - 0.247708 * L20
         + 0.858086 * (L2m2 * n.x * n.y + L21 * n.x * n.z + L2m1 * n.y * n.z)
         + 1.023328 * (L11 * n.x + L1m1 * n.y + L10 * n.z);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
