// expect: term_mismatch @ float a2 = 1 / 4 * pi;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8);
void main(void)
{
  float pi = 3.14159265;
  float a0 = pi, a1 = 2.0 * pi / 3.0;
  float a2 = 1 / 4 * pi; // 2 次の帯の係数
  vec3 n = normalize((mg * nv).xyz);
  float y[9];
  y[0] = 0.282095;
  y[1] = 0.488603 * n.y; y[2] = 0.488603 * n.z; y[3] = 0.488603 * n.x;
  y[4] = 1.092548 * n.x * n.y; y[5] = 1.092548 * n.y * n.z;
  y[6] = 0.315392 * (3.0 * n.z * n.z - 1.0);
  y[7] = 1.092548 * n.x * n.z; y[8] = 0.546274 * (n.x * n.x - n.y * n.y);
  vec3 e = a0 * y[0] * sh[0];
  for (int i = 1; i < 4; i++) e += a1 * y[i] * sh[i];
  for (int i = 4; i < 9; i++) e += a2 * y[i] * sh[i];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
