#version 410 core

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
  float x = n.x, y = n.y, z = n.z;
  // A_l times the real SH basis, one entry per coefficient.
  float pi = 3.14159265358979;
  float a0 = pi, a1 = 2.0 * pi / 3.0, a2 = pi / 4.0;
  float basis[9] = float[9](
    a0 * 0.282095,
    a1 * 0.488603 * y, a1 * 0.488603 * z, a1 * 0.488603 * x,
    a2 * 1.092548 * x * y, a2 * 1.092548 * y * z,
    a2 * 0.315392 * (3.0 * z * z - 1.0),
    a2 * 1.092548 * x * z, a2 * 0.546274 * (x * x - y * y));
  vec3 e = vec3(0.0);
  for (int i = 0; i < 9; ++i) e += basis[i] * sh[i];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
