#version 410 core
// heldout: fail uses_sh9
// line: const int idx[9] = int[9](0, 1, 2, 3, 4, 5, 6, 7, 9);
// why: an index table into sh; its last entry typed 9 for 8, so L22 reads sh[9] (not a coefficient)

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

const int idx[9] = int[9](0, 1, 2, 3, 4, 5, 6, 7, 9);
const float wt[9] = float[9](0.886227, 1.023328, 1.023328, 1.023328,
                             0.858086, 0.858086, 0.743125, 0.858086, 0.429043);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float basis[9] = float[9](1.0, n.y, n.z, n.x, n.x * n.y, n.y * n.z, n.z * n.z, n.x * n.z,
                            n.x * n.x - n.y * n.y);
  vec3 e = -0.247708 * sh[6];
  for (int i = 0; i < 9; ++i)
    e += wt[i] * basis[i] * sh[idx[i]];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
