#version 410 core
// heldout: fail term_mismatch
// line: const float k[5] = float[5]
// why: the constants in a table with k2 and k3 in each other's place: band 1 weighted by 2*0.743125, the z^2 term by 0.511664
//

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

// k[0..4] = k1..k5
const float k[5] = float[5](0.429043, 0.743125, 0.511664, 0.886227, 0.247708);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 e = k[0] * sh[8] * (x * x - y * y) + k[2] * sh[6] * z * z + k[3] * sh[0] - k[4] * sh[6]
         + 2.0 * k[0] * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 2.0 * k[1] * (sh[3] * x + sh[1] * y + sh[2] * z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
