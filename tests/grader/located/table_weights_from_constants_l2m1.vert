// expect: term_mismatch @ const float W[9] = float[9](K[3], 2.0 * K[1], 2.0 * K[1], 2.0 * K[1], 2.0 * K[0], 2.0 * K[1],
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float K[5] = float[5](0.429043, 0.511664, 0.743125, 0.886227, 0.247708);
const float W[9] = float[9](K[3], 2.0 * K[1], 2.0 * K[1], 2.0 * K[1], 2.0 * K[0], 2.0 * K[1],
                            K[2], 2.0 * K[0], K[0]);
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float Y[9] = float[9](1.0, n.y, n.z, n.x, n.x * n.y, n.y * n.z, n.z * n.z, n.x * n.z, n.x * n.x - n.y * n.y);
  vec3 e = -K[4] * sh[6];
  for (int i = 0; i < 9; i++)
    e += W[i] * Y[i] * sh[i];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
