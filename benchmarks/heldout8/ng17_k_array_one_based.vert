#version 410 core
// heldout: fail term_mismatch
// line: vec3 e = k[1] * sh[8] * (x * x - y * y)
// why: k1..k5 are stored 0-based in k[]; the L22 term reads k[1] (k2) where k1 is k[0]

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

// k1, k2, k3, k4, k5
const float k[5] = float[5](0.429043, 0.511664, 0.743125, 0.886227, 0.247708);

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
  float x = n.x, y = n.y, z = n.z;
  vec3 e = k[1] * sh[8] * (x * x - y * y) + k[2] * sh[6] * z * z + k[3] * sh[0] - k[4] * sh[6]
         + 2.0 * k[0] * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 2.0 * k[1] * (sh[3] * x + sh[1] * y + sh[2] * z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
