#version 410 core
// heldout: fail term_mismatch
// line: const int index[9] = int[9](8, 6, 0, 4, 5, 5, 3, 1, 2);
// why: the terms are listed in the slide's order (L22, L20, L00, L2-2, L21, L2-1, L11, L1-1, L10) with a table of sh indices; L21's entry is 5 instead of 7, so L2-1 is read twice and L21 never.

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

// the slide's terms, in the slide's order
const int index[9] = int[9](8, 6, 0, 4, 5, 5, 3, 1, 2);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  float term[9];
  term[0] = 0.429043 * (x * x - y * y);   // L22
  term[1] = 0.743125 * z * z - 0.247708;  // L20
  term[2] = 0.886227;                     // L00
  term[3] = 2.0 * 0.429043 * x * y;       // L2-2
  term[4] = 2.0 * 0.429043 * x * z;       // L21
  term[5] = 2.0 * 0.429043 * y * z;       // L2-1
  term[6] = 2.0 * 0.511664 * x;           // L11
  term[7] = 2.0 * 0.511664 * y;           // L1-1
  term[8] = 2.0 * 0.511664 * z;           // L10

  vec3 e = vec3(0.0);
  for (int t = 0; t < 9; ++t)
    e += term[t] * sh[index[t]];

  idiff = kdiff * e;
  gl_Position = mc * pv;
}
