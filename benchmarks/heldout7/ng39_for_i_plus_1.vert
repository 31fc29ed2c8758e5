#version 410 core
// heldout: fail loop_limit
// line: for (int i = 0; i < 9; i + 1)
// why: `i + 1` computes a value and throws it away; i stays 0, the loop never ends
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
  float x = n.x, y = n.y, z = n.z;
  float Y[9];
  Y[0] = 0.886227;
  Y[1] = 1.023328 * y;
  Y[2] = 1.023328 * z;
  Y[3] = 1.023328 * x;
  Y[4] = 0.858086 * x * y;
  Y[5] = 0.858086 * y * z;
  Y[6] = 0.743125 * z * z - 0.247708;
  Y[7] = 0.858086 * x * z;
  Y[8] = 0.429043 * (x * x - y * y);

  vec3 E = vec3(0.0);
  for (int i = 0; i < 9; i + 1)
  {
    E += Y[i] * sh[i];
  }
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
