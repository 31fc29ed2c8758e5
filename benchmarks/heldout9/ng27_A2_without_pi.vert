#version 410 core
// heldout: fail term_mismatch
// line: return 0.25;
// why: band weights by a function of l; A2 = pi / 4 written 0.25 (pi forgotten)

const float PI = 3.14159265;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

float A(int l)
{
  if (l == 0) return PI;
  if (l == 1) return 2.0 * PI / 3.0;
  return 0.25;
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 E = A(0) * 0.282095 * sh[0]
         + A(1) * 0.488603 * (sh[1] * n.y + sh[2] * n.z + sh[3] * n.x)
         + A(2) * (1.092548 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z)
                 + 0.315392 * sh[6] * (3.0 * n.z * n.z - 1.0)
                 + 0.546274 * sh[8] * (n.x * n.x - n.y * n.y));
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
