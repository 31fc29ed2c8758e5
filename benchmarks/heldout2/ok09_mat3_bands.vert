#version 410 core
// heldout: pass
// why: each band as a mat3 whose columns are coefficients, times a vector of basis values

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);

  // columns: L11, L1-1, L10 against (x, y, z)
  mat3 band1 = mat3(sh[3], sh[1], sh[2]);
  // columns: L2-2, L2-1, L21 against (xy, yz, xz)
  mat3 cross = mat3(sh[4], sh[5], sh[7]);
  vec3 products = vec3(n.x * n.y, n.y * n.z, n.x * n.z);

  vec3 e = 0.886227 * sh[0]
         + 1.023328 * (band1 * n)
         + 0.858086 * (cross * products)
         + 0.429043 * sh[8] * (n.x * n.x - n.y * n.y)
         + sh[6] * (0.743125 * n.z * n.z - 0.247708);

  idiff = 0.8 * e;
  gl_Position = mc * pv;
}
