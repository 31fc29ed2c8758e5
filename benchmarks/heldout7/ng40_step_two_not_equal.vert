#version 410 core
// heldout: fail loop_limit
// line: for (int i = 0; i != 9; i += 2)
// why: two coefficients per pass with `i != 9` as the end test: i runs 0, 2, 4, 6, 8, 10, ... and never equals 9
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
  float w[10] = float[10](0.886227, 1.023328, 1.023328, 1.023328,
                          0.858086, 0.858086, 0.743125, 0.858086, 0.429043, 0.0);
  float b[10] = float[10](1.0, y, z, x, x * y, y * z, z * z, x * z, x * x - y * y, 0.0);

  vec3 E = -0.247708 * sh[6];
  // two terms per pass
  for (int i = 0; i != 9; i += 2)
  {
    E += w[i] * b[i] * sh[i];
    E += w[i + 1] * b[i + 1] * sh[i + 1];
  }
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
