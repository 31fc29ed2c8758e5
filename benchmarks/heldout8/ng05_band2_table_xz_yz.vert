#version 410 core
// heldout: fail term_mismatch
// line: const int idx2[5] = int[5](4, 5, 7, 6, 8);
// why: basis order is xy, xz, yz, zz, xx-yy but the index table is in sh order: xz gets L2-1 and yz gets L21

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

// band 2: basis and weight per entry
const int idx2[5] = int[5](4, 5, 7, 6, 8);
const float w2[5] = float[5](2.0 * k1, 2.0 * k1, 2.0 * k1, k3, k1);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float b2[5];
  b2[0] = n.x * n.y;
  b2[1] = n.x * n.z;
  b2[2] = n.y * n.z;
  b2[3] = n.z * n.z;
  b2[4] = n.x * n.x - n.y * n.y;

  vec3 E = k4 * sh[0] - k5 * sh[6] + 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  for (int j = 0; j < 5; ++j)
  {
    E += w2[j] * b2[j] * sh[idx2[j]];
  }

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
