#version 410 core
// heldout: fail channel_mismatch
// line: float B = irr(sh[0].b, sh[1].b, sh[2].b, sh[3].b, sh[4].g,
// why: one float function per channel; the blue call reads L2-2 from the green channel

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

float irr(float L00, float L1m1, float L10, float L11, float L2m2,
          float L2m1, float L20, float L21, float L22, vec3 n)
{
  return 0.429043 * L22 * (n.x * n.x - n.y * n.y) + 0.743125 * L20 * n.z * n.z
       + 0.886227 * L00 - 0.247708 * L20
       + 0.858086 * (L2m2 * n.x * n.y + L21 * n.x * n.z + L2m1 * n.y * n.z)
       + 1.023328 * (L11 * n.x + L1m1 * n.y + L10 * n.z);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float R = irr(sh[0].r, sh[1].r, sh[2].r, sh[3].r, sh[4].r,
                sh[5].r, sh[6].r, sh[7].r, sh[8].r, n);
  float G = irr(sh[0].g, sh[1].g, sh[2].g, sh[3].g, sh[4].g,
                sh[5].g, sh[6].g, sh[7].g, sh[8].g, n);
  float B = irr(sh[0].b, sh[1].b, sh[2].b, sh[3].b, sh[4].g,
                sh[5].b, sh[6].b, sh[7].b, sh[8].b, n);
  idiff = kdiff * vec3(R, G, B);
  gl_Position = mc * pv;
}
