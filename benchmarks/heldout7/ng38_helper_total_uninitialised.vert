#version 410 core
// heldout: fail uninitialized_read
// line: vec3 total;
// why: the helper's accumulator is declared without a value and summed into in the loop
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float weights[9] = float[9](0.886227, 1.023328, 1.023328, 1.023328,
                                  0.858086, 0.858086, 0.743125, 0.858086, 0.429043);

vec3 shIrradiance(vec3 n)
{
  float basis[9] = float[9](1.0, n.y, n.z, n.x, n.x * n.y, n.y * n.z, n.z * n.z, n.x * n.z,
                            n.x * n.x - n.y * n.y);
  vec3 total;
  for (int i = 0; i < 9; i++)
    total += weights[i] * basis[i] * sh[i];
  return total - 0.247708 * sh[6];
}

void main(void)
{
  idiff = kdiff * shIrradiance(normalize((mg * nv).xyz));
  gl_Position = mc * pv;
}
