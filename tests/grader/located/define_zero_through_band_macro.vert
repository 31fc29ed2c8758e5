// expect: term_mismatch @ #define C1 (1 / 4 * 1.716172)
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
#define C1 (1 / 4 * 1.716172)
#define C2 0.511664
#define C3 0.743125
#define C4 0.886227
#define C5 0.247708
#define SQUARES(v) (C1 * sh[8] * ((v).x * (v).x - (v).y * (v).y) + C3 * sh[6] * (v).z * (v).z)
#define CROSS(v) (2.0 * C1 * (sh[4] * (v).x * (v).y + sh[7] * (v).x * (v).z + sh[5] * (v).y * (v).z))
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = C4 * sh[0] - C5 * sh[6] + 2.0 * C2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  e += SQUARES(n) + CROSS(n);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
