#version 410 core
// heldout: fail term_mismatch
// line: vec3 e1 = kdiff * 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
// why: kdiff is put into band 1's own definition and again on the sum, so band 1 gets kdiff twice

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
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
  vec3 n = normalize((mg * nv).xyz);

  // band by band
  vec3 e0 = k4 * sh[0];
  vec3 e1 = kdiff * 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  vec3 e2 = k1 * sh[8] * (n.x * n.x - n.y * n.y) + k3 * sh[6] * n.z * n.z - k5 * sh[6]
          + 2.0 * k1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);

  idiff = kdiff * (e0 + e1 + e2);
  gl_Position = mc * pv;
}
