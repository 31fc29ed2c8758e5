#version 410 core
// heldout: fail term_mismatch
// line: idiff = kdiff * e;
// debatable: the output is written in every pass, so output_not_written is not meant; the last pass writes it before L22 is added, so the L22 term is missing
// why: the output assignment put inside the loop above the accumulation; after the last pass it holds the sum of the first eight terms.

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
  gl_Position = mc * pv;
  vec3 n = normalize((mg * nv).xyz);

  float basis[9] = float[9](k4, 2.0 * k2 * n.y, 2.0 * k2 * n.z, 2.0 * k2 * n.x,
                            2.0 * k1 * n.x * n.y, 2.0 * k1 * n.y * n.z, k3 * n.z * n.z,
                            2.0 * k1 * n.x * n.z, k1 * (n.x * n.x - n.y * n.y));

  vec3 e = -k5 * sh[6];
  for (int i = 0; i < 9; i++)
  {
    idiff = kdiff * e;
    e += basis[i] * sh[i];
  }
}
