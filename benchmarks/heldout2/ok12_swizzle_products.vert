#version 410 core
// heldout: pass
// why: the products xy, yz, xz by one swizzled multiply, the band-1 sum by per-channel dot products

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 q = n.xyx * n.yzz;      // (xy, yz, xz)
  vec3 s = n * n;              // (x^2, y^2, z^2)

  // band 1, channel by channel: (L11, L1-1, L10) . (x, y, z)
  vec3 lin = vec3(dot(vec3(sh[3].r, sh[1].r, sh[2].r), n),
                  dot(vec3(sh[3].g, sh[1].g, sh[2].g), n),
                  dot(vec3(sh[3].b, sh[1].b, sh[2].b), n));

  vec3 e = 0.886227 * sh[0] - 0.247708 * sh[6] + 0.743125 * sh[6] * s.z
         + 0.429043 * sh[8] * (s.x - s.y)
         + 0.858086 * (sh[4] * q.x + sh[5] * q.y + sh[7] * q.z)
         + 1.023328 * lin;

  idiff = kdiff * e;
  gl_Position = mc * pv;
}
