// expect: pass
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
#define PI 3.14159265
#define QUARTER (1.0 / 4.0)
#define N_TERMS 9
const vec3 kdiff = vec3(0.8);
const float k1 = PI / 4.0 * 0.5 * sqrt(15.0 / PI) * 0.5;
const float k2 = PI / 3.0 * sqrt(3.0 / (4.0 * PI));
const float k3 = PI / 4.0 * 0.75 * sqrt(5.0 / PI);
const float k4 = PI * 0.5 / sqrt(PI);
const float k5 = QUARTER * PI / 4.0 * sqrt(5.0 / PI);
const float w[N_TERMS] = float[N_TERMS](k4, 2.0 * k2, 2.0 * k2, 2.0 * k2, 2.0 * k1, 2.0 * k1, k3, 2.0 * k1, k1);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float b[N_TERMS] = float[N_TERMS](1.0, n.y, n.z, n.x, n.x * n.y, n.y * n.z, n.z * n.z, n.x * n.z, n.x * n.x - n.y * n.y);
  vec3 e = -k5 * sh[6];
  for (int i = 0; i < N_TERMS; i++)
    e += w[i] * b[i] * sh[i];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
