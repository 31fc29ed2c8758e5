#version 410 core
// heldout: fail term_mismatch
// line: const int idx[9]
// debatable: uses_sh9 (the shifted table reads sh[9] for L22; the docs fold that into the shift)
// why: a table maps the slide's coefficients to sh[] indices, written 1..9 as if sh were 1-based: every coefficient is read one index too far
//

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

// idx[i] = where the i-th coefficient (L00, L1-1, L10, L11, L2-2, L2-1, L20, L21, L22) sits in sh
const int idx[9] = int[9](1, 2, 3, 4, 5, 6, 7, 8, 9);

const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  vec3 L00 = sh[idx[0]], L1m1 = sh[idx[1]], L10 = sh[idx[2]], L11 = sh[idx[3]];
  vec3 L2m2 = sh[idx[4]], L2m1 = sh[idx[5]], L20 = sh[idx[6]], L21 = sh[idx[7]], L22 = sh[idx[8]];

  vec3 e = k1 * L22 * (x * x - y * y) + k3 * L20 * z * z + k4 * L00 - k5 * L20
         + 2.0 * k1 * (L2m2 * x * y + L21 * x * z + L2m1 * y * z)
         + 2.0 * k2 * (L11 * x + L1m1 * y + L10 * z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
