#version 410 core
// heldout: fail term_mismatch
// line: 0.858086, 0.858086, 0.743125, 0.429043, 0.429043);
// why: weight table per coefficient; the L21 entry typed k1 (0.429043) instead of 2 k1 (0.858086)

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

const float w[9] = float[9](0.886227, 1.023328, 1.023328, 1.023328,
                            0.858086, 0.858086, 0.743125, 0.429043, 0.429043);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float Y[9] = float[9](1.0, n.y, n.z, n.x, n.x * n.y, n.y * n.z, n.z * n.z, n.x * n.z,
                        n.x * n.x - n.y * n.y);
  vec3 E = -0.247708 * sh[6];
  for (int c = 0; c < 3; c++)
    for (int i = 0; i < 9; i++)
      E[c] += w[i] * Y[i] * sh[i][c];
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
