#version 410 core
// heldout: fail normal_vector
// line: vec4 N = normalize(mg * nv);
// why: nv.w = 1 and mg keeps it, so the vec4 (n, 1) is normalised: the normal's xyz is 1/sqrt(2) long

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
const float k5 = 0.247708;

void main(void)
{
  vec4 N = normalize(mg * nv);
  vec3 E = k1 * sh[8] * (N.x * N.x - N.y * N.y) + k3 * sh[6] * N.z * N.z + k4 * sh[0] - k5 * sh[6]
         + 2 * k1 * (sh[4] * N.x * N.y + sh[7] * N.x * N.z + sh[5] * N.y * N.z)
         + 2 * k2 * (sh[3] * N.x + sh[1] * N.y + sh[2] * N.z);
  idiff = vec3(0.8) * E;
  gl_Position = mc * pv;
}
