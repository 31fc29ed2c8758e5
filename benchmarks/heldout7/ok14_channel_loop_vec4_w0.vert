#version 410 core
// heldout: pass
// why: per-channel loop, the normal as vec4(nv.xyz, 0.0), dot products with basis vectors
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
  vec3 n = normalize((mg * vec4(nv.xyz, 0.0)).xyz);
  vec3 lin = vec3(n.x, n.y, n.z);                    // for L11, L1-1, L10
  vec3 crs = vec3(n.x * n.y, n.y * n.z, n.x * n.z);  // for L2-2, L2-1, L21
  vec3 e = vec3(0.0);
  for (int c = 0; c < 3; c++)
  {
    vec3 l1 = vec3(sh[3][c], sh[1][c], sh[2][c]);
    vec3 l2 = vec3(sh[4][c], sh[5][c], sh[7][c]);
    e[c] = 0.886227 * sh[0][c] - 0.247708 * sh[6][c]
         + 1.023328 * dot(l1, lin)
         + 0.858086 * dot(l2, crs)
         + 0.743125 * sh[6][c] * n.z * n.z
         + 0.429043 * sh[8][c] * (n.x * n.x - n.y * n.y);
  }
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
