#version 410 core
// heldout: fail term_mismatch
// line: - k5 * sh[2]
// why: the k5 term reads sh[2] (L10) instead of sh[6] (L20)

const vec3 kdiff = vec3(0.8, 0.8, 0.8);
const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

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
  vec3 e = k4 * sh[0]
         - k5 * sh[2]
         + k3 * sh[6] * n.z * n.z
         + k1 * sh[8] * (n.x * n.x - n.y * n.y)
         + 2.0 * k1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
         + 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
