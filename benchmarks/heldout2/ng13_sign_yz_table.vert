#version 410 core
// heldout: fail term_mismatch
// line: b[5] = -n.y * n.z;
// why: the basis value of L2-1 is yz, here -yz

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float weight[9] = float[9](0.886227, 1.023328, 1.023328, 1.023328, 0.858086, 0.858086, 1.0, 0.858086, 0.429043);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float b[9];
  b[0] = 1.0;
  b[1] = n.y;
  b[2] = n.z;
  b[3] = n.x;
  b[4] = n.x * n.y;
  b[5] = -n.y * n.z;
  b[6] = 0.743125 * n.z * n.z - 0.247708;
  b[7] = n.x * n.z;
  b[8] = n.x * n.x - n.y * n.y;

  vec3 e = vec3(0.0);
  for (int i = 0; i < 9; i++) e += weight[i] * b[i] * sh[i];

  idiff = vec3(0.8) * e;
  gl_Position = mc * pv;
}
