#version 410 core
// heldout: fail term_mismatch
// line: #define ZTERM(L) (C3 * (L) * z * z + C5 * (L))
// why: the macro body adds c5 L20 instead of subtracting it (sign of the k5 term)

#define C1 0.429043
#define C2 0.511664
#define C3 0.743125
#define C4 0.886227
#define C5 0.247708

#define ZTERM(L) (C3 * (L) * z * z + C5 * (L))

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x;
  float y = n.y;
  float z = n.z;

  vec3 E = C4 * sh[0] + ZTERM(sh[6])
         + C1 * sh[8] * (x * x - y * y)
         + 2.0 * C1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 2.0 * C2 * (sh[3] * x + sh[1] * y + sh[2] * z);

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
