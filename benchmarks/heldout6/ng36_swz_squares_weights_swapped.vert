#version 410 core
// heldout: fail term_mismatch
// line: vec2(k3 * sh[6][c], k1 * sh[8][c])
// why: the pair against (x^2 - y^2, z^2) is written the other way round: L20 on x^2 - y^2, L22 on z^2
//
// ggsample10: bands 0 and 1 as one dot product with vec4(n, 1), band 2 by swizzles
//

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec4 n1 = vec4(n, 1.0);

  // (x, y, z, 1) . (2 k2 L11, 2 k2 L1-1, 2 k2 L10, k4 L00)
  vec4 a = vec4(2.0 * k2, 2.0 * k2, 2.0 * k2, k4);
  // the cross products (xy, yz, xz) and the two squares (x^2 - y^2, z^2)
  vec3 q = n.xyx * n.yzz;
  vec2 s = vec2(n.x * n.x - n.y * n.y, n.z * n.z);

  vec3 e = vec3(0.0);
  for (int c = 0; c < 3; c++)
  {
    vec4 lin = vec4(sh[3][c], sh[1][c], sh[2][c], sh[0][c]);
    vec3 crs = vec3(sh[4][c], sh[5][c], sh[7][c]);
    e[c] = dot(n1, a * lin)
         + 2.0 * k1 * dot(q, crs)
         + dot(s, vec2(k3 * sh[6][c], k1 * sh[8][c]))
         - k5 * sh[6][c];
  }
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
