#version 410 core
// heldout: pass
// why: accumulator declared without a value but assigned before any read; band weight by a ternary of l
#define M_PI 3.141592653589793

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

float bandWeight(int l)
{
  return l == 0 ? M_PI : (l == 1 ? 2.0 * M_PI / 3.0 : M_PI / 4.0);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  vec3 total;
  total = bandWeight(0) * 0.282095 * sh[0];
  total += bandWeight(1) * 0.488603 * (sh[1] * y + sh[2] * z + sh[3] * x);
  total += bandWeight(2) * (1.092548 * (sh[4] * x * y + sh[5] * y * z + sh[7] * x * z)
                          + 0.315392 * sh[6] * (3.0 * z * z - 1.0)
                          + 0.546274 * sh[8] * (x * x - y * y));
  idiff = kdiff * total;
  gl_Position = mc * pv;
}
