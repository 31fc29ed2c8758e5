#version 410 core
// heldout: fail loop_limit
// debatable: the fix is moving `i++;` (the line after the closing brace) inside; both lines are accepted
// line: while (i < 9) { | i++;  // next
// why: the loop's increment typed after the closing brace: i stays 0 and the loop never ends

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

const float W[9] = float[9](0.886227, 1.023328, 1.023328, 1.023328,
                            0.858086, 0.858086, 0.743125, 0.858086, 0.429043);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float b[9] = float[9](1.0, n.y, n.z, n.x, n.x * n.y, n.y * n.z, n.z * n.z, n.x * n.z,
                        n.x * n.x - n.y * n.y);
  vec3 E = -0.247708 * sh[6];
  int i = 0;
  while (i < 9) {
    E += W[i] * b[i] * sh[i];
  }
  i++;  // next
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
