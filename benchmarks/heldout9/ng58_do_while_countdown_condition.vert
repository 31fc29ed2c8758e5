#version 410 core
// heldout: fail loop_limit
// line: } while (k < 9); | do {
// debatable: the loop may be named by its do line or its while line; both are accepted
// why: counting down from 8 with the condition of the counting-up loop: k < 9 stays true

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float w[9] = float[9](0.886227, 1.023328, 1.023328, 1.023328,
                        0.858086, 0.858086, 0.743125, 0.858086, 0.429043);
  float y[9] = float[9](1.0, n.y, n.z, n.x, n.x * n.y, n.y * n.z, n.z * n.z, n.x * n.z,
                        n.x * n.x - n.y * n.y);
  vec3 E = -0.247708 * sh[6];
  int k = 8;
  do {
    E += w[k] * y[k] * sh[k];
    k--;
  } while (k < 9);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
