#version 410 core
// heldout: pass
// why: band 1 and the cross terms as swizzled products, each colour channel by dot()

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc, mg;
uniform vec3 sh[10];
out vec3 idiff;

const vec3 kdiff = vec3(0.8);

void main()
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 c = n.xyx * n.yzz;          // (xy, yz, xz)
  vec3 s = n * n;                  // (xx, yy, zz)

  // columns: L11 L1-1 L10 for band 1, L2-2 L2-1 L21 for the cross terms
  mat3 B1 = mat3(sh[3], sh[1], sh[2]);
  mat3 B2 = mat3(sh[4], sh[5], sh[7]);

  vec3 e = 0.886227 * sh[0] - 0.247708 * sh[6]
         + 1.023328 * (B1 * n)
         + 0.858086 * (B2 * c)
         + 0.743125 * sh[6] * s.z
         + 0.429043 * sh[8] * (s.x - s.y);

  idiff = kdiff * e;
  gl_Position = mc * pv;
}
