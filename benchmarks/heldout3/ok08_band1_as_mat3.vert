#version 410 core
// heldout: pass
// why: band 1 as a mat3 whose columns are L11, L1-1, L10 times n; band 2's cross terms as a dot-like sum of swizzled products.

const vec3 kdiff = vec3(0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);

  // columns: x -> L11, y -> L1-1, z -> L10
  mat3 band1 = mat3(sh[3], sh[1], sh[2]);
  // columns: xy -> L2-2, yz -> L2-1, zx -> L21
  mat3 cross = mat3(sh[4], sh[5], sh[7]);
  vec3 products = n * n.yzx;          // (xy, yz, zx)

  vec3 e = 0.886227 * sh[0]
         + 2.0 * 0.511664 * (band1 * n)
         + 2.0 * 0.429043 * (cross * products)
         + 0.429043 * sh[8] * (n.x * n.x - n.y * n.y)
         + sh[6] * (0.743125 * n.z * n.z - 0.247708);

  idiff = kdiff * e;
  gl_Position = mc * pv;
}
