#version 410 core
// heldout: fail term_mismatch
// line: Basis b = Basis(1.0, n.xyz,
// why: the struct's band-1 field is in sh order (L1-1, L10, L11), i.e. (y, z, x); initialised with n.xyz

struct Basis
{
  float c;      // L00
  vec3 lin;     // L1-1, L10, L11
  vec3 cross3;  // L2-2, L2-1, L21
  float zz;     // L20
  float diff;   // L22
};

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
  vec3 n = normalize((mg * nv).xyz);
  Basis b = Basis(1.0, n.xyz,
                  vec3(n.x * n.y, n.y * n.z, n.x * n.z),
                  n.z * n.z, n.x * n.x - n.y * n.y);

  vec3 E = 0.886227 * b.c * sh[0]
         + 1.023328 * (b.lin.x * sh[1] + b.lin.y * sh[2] + b.lin.z * sh[3])
         + 0.858086 * (b.cross3.x * sh[4] + b.cross3.y * sh[5] + b.cross3.z * sh[7])
         + 0.743125 * b.zz * sh[6] - 0.247708 * sh[6]
         + 0.429043 * b.diff * sh[8];

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
