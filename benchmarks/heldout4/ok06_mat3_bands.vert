#version 410 core
// heldout: pass
// why: band 1 and the mixed band-2 terms written as mat3 products: mat3(sh[3], sh[1], sh[2]) * n is sh[3] x + sh[1] y + sh[2] z
//

const vec3 kdiff = vec3(0.8);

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

  mat3 linear = mat3(sh[3], sh[1], sh[2]);          // columns: x, y, z
  mat3 mixed = mat3(sh[4], sh[7], sh[5]);           // columns: xy, xz, yz
  vec3 products = vec3(n.x * n.y, n.x * n.z, n.y * n.z);

  vec3 e = 0.886227 * sh[0] - 0.247708 * sh[6]
         + 1.023328 * (linear * n)
         + 0.858086 * (mixed * products)
         + 0.429043 * (n.x * n.x - n.y * n.y) * sh[8]
         + 0.743125 * n.z * n.z * sh[6];

  idiff = kdiff * e;
  gl_Position = mc * pv;
}
