#version 410 core
// heldout: fail uninitialized_read
// line: float e[3];
// why: the per-channel sums e[c] += ... start from an undefined value (the array is never set to 0)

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
  float Y[9] = float[9](0.886227,
                        1.023328 * n.y, 1.023328 * n.z, 1.023328 * n.x,
                        0.858086 * n.x * n.y, 0.858086 * n.y * n.z,
                        0.743125 * n.z * n.z - 0.247708,
                        0.858086 * n.x * n.z,
                        0.429043 * (n.x * n.x - n.y * n.y));

  float e[3];
  for (int c = 0; c < 3; c++)
  {
    for (int i = 0; i < 9; i++)
    {
      e[c] += Y[i] * sh[i][c];
    }
  }

  idiff = kdiff * vec3(e[0], e[1], e[2]);
  gl_Position = mc * pv;
}
