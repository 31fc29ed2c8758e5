#version 410 core
// heldout: fail normal_vector
// line: vec3 n = (mg * nv).xyz * inversesqrt(dot(nv, nv));
// why: normalised by hand with the length of the vec4 nv (w = 1): the normal has length 1/sqrt(2)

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
  vec3 n = (mg * nv).xyz * inversesqrt(dot(nv, nv));
  vec3 e = k1 * sh[8] * (n.x * n.x - n.y * n.y) + k3 * sh[6] * n.z * n.z + k4 * sh[0] - k5 * sh[6]
         + 2.0 * k1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
         + 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
