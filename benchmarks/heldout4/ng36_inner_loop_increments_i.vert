#version 410 core
// heldout: fail loop_limit
// line: for (int j = 0; j < 3; ++i)
// why: the nine weights in a mat3 walked by two nested loops; the inner loop steps i instead of j, so it never ends
//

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
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  // W[i][j] is the weight of sh[3 * i + j]
  mat3 W = mat3(k4, 2.0 * k2 * y, 2.0 * k2 * z,
                2.0 * k2 * x, 2.0 * k1 * x * y, 2.0 * k1 * y * z,
                k3 * z * z - k5, 2.0 * k1 * x * z, k1 * (x * x - y * y));

  vec3 E = vec3(0.0);
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++i)
    {
      E += W[i][j] * sh[3 * i + j];
    }
  }

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
