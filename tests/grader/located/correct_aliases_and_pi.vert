// expect: pass
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float PI = 3.14159265;
const vec3 kdiff = vec3(0.8);
const vec3 albedo = kdiff;
const float k1 = PI / 4.0 * 0.25 * sqrt(15.0 / PI), k2 = PI / 3.0 * sqrt(3.0 / (4.0 * PI));
const float k3 = PI / 4.0 * 0.75 * sqrt(5.0 / PI), k4 = sqrt(PI) / 2.0, k5 = PI / 4.0 * 0.25 * sqrt(5.0 / PI);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 L00 = sh[0], L1m1 = sh[1], L10 = sh[2], L11 = sh[3];
  vec3 L2m2 = sh[4], L2m1 = sh[5], L20 = sh[6], L21 = sh[7], L22 = sh[8];
  vec3 e = k1 * L22 * (n.x * n.x - n.y * n.y) + k3 * L20 * n.z * n.z + k4 * L00 - k5 * L20
         + 2.0 * k1 * (L2m2 * n.x * n.y + L21 * n.x * n.z + L2m1 * n.y * n.z)
         + 2.0 * k2 * (L11 * n.x + L1m1 * n.y + L10 * n.z);
  idiff = albedo * e;
  gl_Position = mc * pv;
}
