#version 410 core
// heldout: fail extra_term
// line: #define DIFF_SQ(a, b) a * a - b * b
// why: the function-like macro has no brackets round its body: K1 * L22 * DIFF_SQ(x, y) is K1 L22 x x - y y

#define K1 0.429043
#define K2 0.511664
#define K3 0.743125
#define K4 0.886227
#define K5 0.247708
#define DIFF_SQ(a, b) a * a - b * b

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
  vec3 E = K4 * sh[0] - K5 * sh[6] + K3 * sh[6] * n.z * n.z
         + 2.0 * K2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z)
         + 2.0 * K1 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z)
         + K1 * sh[8] * DIFF_SQ(n.x, n.y);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
