#version 410 core
// heldout: pass
// why: constant weight and basis tables, summed in a do-while loop; k3 z^2 - k5 folded into the basis of L20

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

// 2 k2 = 1.023328, 2 k1 = 0.858086
const float K[9] = float[9](0.886227, 1.023328, 1.023328, 1.023328,
                            0.858086, 0.858086, 1.0, 0.858086, 0.429043);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  float basis[9] = float[9](1.0, y, z, x, x * y, y * z,
                            0.743125 * z * z - 0.247708, x * z, x * x - y * y);

  vec3 sum = vec3(0.0);
  int i = 0;
  do
  {
    sum += K[i] * basis[i] * sh[i];
    i++;
  } while (i < 9);

  idiff = vec3(0.8, 0.8, 0.8) * sum;
  gl_Position = mc * pv;
}
