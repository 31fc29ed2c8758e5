#version 410 core
// heldout: fail term_mismatch
// line: + c3 * sh[6] * sq.y
// why: the squares are in sq = n * n; the L20 term takes sq.y (y^2) instead of sq.z

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float c1 = 0.429043;
const float c2 = 0.511664;
const float c3 = 0.743125;
const float c4 = 0.886227;
const float c5 = 0.247708;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 sq = n * n;

  vec3 E = c1 * sh[8] * (sq.x - sq.y)
         + c3 * sh[6] * sq.y
         + c4 * sh[0] - c5 * sh[6]
         + 2.0 * c1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
         + 2.0 * c2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
