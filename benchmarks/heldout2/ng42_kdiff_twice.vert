#version 410 core
// heldout: fail scale
// line: idiff = c * kdiff * ldiff;
// why: the diffuse colour already includes kdiff, and it is multiplied in again with the template's line (factor 0.8)

const vec3 ldiff = vec3(1.0, 1.0, 1.0);
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

vec3 shIrradiance(vec3 n)
{
  return 0.429043 * sh[8] * (n.x * n.x - n.y * n.y) + 0.743125 * sh[6] * n.z * n.z
       + 0.886227 * sh[0] - 0.247708 * sh[6]
       + 0.858086 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
       + 1.023328 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 c = kdiff * shIrradiance(n);
  idiff = c * kdiff * ldiff;
  gl_Position = mc * pv;
}
