#version 410 core
// heldout: fail term_mismatch
// line: float x2y2 = dot(n.xy, n.xy);
// why: "x^2 - y^2" shortened to dot(n.xy, n.xy), which is x^2 + y^2

const vec3 kdiff = vec3(0.8, 0.8, 0.8);
const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x2y2 = dot(n.xy, n.xy);
  float z2 = n.z * n.z;
  vec3 e = k1 * sh[8] * x2y2 + k3 * sh[6] * z2 + k4 * sh[0] - k5 * sh[6]
         + 2.0 * k1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
         + 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
