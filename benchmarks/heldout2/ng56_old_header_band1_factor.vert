#version 150 core
#extension GL_ARB_explicit_attrib_location : enable
// heldout: fail term_mismatch
// line: vec3 E1 = k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
// why: the old template's header; the linear terms need 2 k2, the factor 2 is missing

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[9];

out vec3 idiff;

const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

void main(void)
{
  vec3 n = normalize(mat3(mg) * nv.xyz);
  vec3 E0 = k4 * sh[0];
  vec3 E1 = k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  vec3 E2 = k1 * sh[8] * (n.x * n.x - n.y * n.y) + k3 * sh[6] * n.z * n.z - k5 * sh[6]
          + 2.0 * k1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);
  idiff = vec3(0.8, 0.8, 0.8) * (E0 + E1 + E2);
  gl_Position = mc * pv;
}
