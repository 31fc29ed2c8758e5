#version 410 core
// heldout: fail compile_error
// line: + 2.0 * k1 * (L2_2 * x * y
// why: declared L2m2 but typed L2_2 in the formula (undeclared identifier)

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
  vec3 L00 = sh[0], L1m1 = sh[1], L10 = sh[2], L11 = sh[3];
  vec3 L2m2 = sh[4], L2m1 = sh[5], L20 = sh[6], L21 = sh[7], L22 = sh[8];
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 E = k1 * L22 * (x * x - y * y) + k3 * L20 * z * z + k4 * L00 - k5 * L20
         + 2.0 * k1 * (L2_2 * x * y + L21 * x * z + L2m1 * y * z)
         + 2.0 * k2 * (L11 * x + L1m1 * y + L10 * z);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
