#version 410 core
// heldout: fail term_mismatch
// line: vec3 e0 = k4 * sh[0] + k3 * sh[6] * z * z;
// why: the - k5 L20 term is left out

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 e0 = k4 * sh[0] + k3 * sh[6] * z * z;
  vec3 e1 = 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z);
  vec3 e2 = k1 * sh[8] * (x * x - y * y) + 2.0 * k1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z);
  idiff = vec3(0.8) * (e0 + e1 + e2);
  gl_Position = mc * pv;
}
