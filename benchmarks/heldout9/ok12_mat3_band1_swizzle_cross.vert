#version 410 core
// heldout: pass
// why: band 1 as a mat3 of coefficient columns times n, cross terms from n.xyz * n.yzx

const vec3 kdiff = vec3(0.8, 0.8, 0.8);
const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 sq = n * n;
  vec3 cr = n.xyz * n.yzx;           // (xy, yz, zx)

  mat3 B1 = mat3(sh[3], sh[1], sh[2]);        // columns: L11 (x), L1-1 (y), L10 (z)
  mat3 B2 = mat3(sh[4], sh[5], sh[7]);        // columns: L2-2 (xy), L2-1 (yz), L21 (zx)

  vec3 e = k4 * sh[0] - k5 * sh[6] + k3 * sh[6] * sq.z + k1 * sh[8] * (sq.x - sq.y)
         + 2.0 * k2 * (B1 * n)
         + 2.0 * k1 * (B2 * cr);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
