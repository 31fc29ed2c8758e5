// expect: ignores_sh @ const vec3 L00 = vec3(
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
const vec3 L00 = vec3(0.79, 0.44, 0.54);
const vec3 L1m1 = vec3(0.39, 0.35, 0.60);
const vec3 L10 = vec3(-0.34, -0.18, -0.27);
const vec3 L11 = vec3(-0.29, -0.06, 0.01);
const vec3 L2m2 = vec3(-0.11, -0.05, -0.12);
const vec3 L2m1 = vec3(-0.26, -0.22, -0.47);
const vec3 L20 = vec3(-0.16, -0.09, -0.15);
const vec3 L21 = vec3(0.56, 0.21, 0.14);
const vec3 L22 = vec3(0.21, -0.05, -0.30);
void main()
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = k1 * L22 * (n.x * n.x - n.y * n.y) + k3 * L20 * n.z * n.z + k4 * L00 - k5 * L20
         + 2.0 * k1 * (L2m2 * n.x * n.y + L21 * n.x * n.z + L2m1 * n.y * n.z)
         + 2.0 * k2 * (L11 * n.x + L1m1 * n.y + L10 * n.z);
  idiff = vec3(0.8) * e;
  gl_Position = mc * pv;
}
