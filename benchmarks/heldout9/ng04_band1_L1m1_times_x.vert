#version 410 core
// heldout: fail term_mismatch
// line: vec3 lin = sh[3] * n.x + sh[1] * n.x + sh[2] * n.z;
// why: band 1 split into its own temporary; L1-1 multiplied by x instead of y

const vec3 kdiff = vec3(0.8, 0.8, 0.8);
const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 con = k4 * sh[0] - k5 * sh[6];
  vec3 lin = sh[3] * n.x + sh[1] * n.x + sh[2] * n.z;
  vec3 qua = k1 * sh[8] * (n.x * n.x - n.y * n.y) + k3 * sh[6] * n.z * n.z
           + 2.0 * k1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);
  idiff = kdiff * (con + 2.0 * k2 * lin + qua);
  gl_Position = mc * pv;
}
