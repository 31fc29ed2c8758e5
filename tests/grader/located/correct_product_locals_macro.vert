// expect: pass
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
#define DIFF(a, b) ((a) - (b))
#define AMB (0.886227 * sh[0] - 0.247708 * sh[6])
const float W[9] = float[9](0.886227, 1.023328, 1.023328, 1.023328, 0.858086, 0.858086, 0.743125, 0.858086, 0.429043);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float xx = n.x * n.x, yy = n.y * n.y, zz = n.z * n.z;
  float xy = n.x * n.y, xz = n.x * n.z, yz = n.y * n.z;
  vec3 e = AMB + W[8] * sh[8] * DIFF(xx, yy) + W[6] * sh[6] * zz
         + W[4] * sh[4] * xy + W[7] * sh[7] * xz + W[5] * sh[5] * yz
         + W[3] * sh[3] * n.x + W[1] * sh[1] * n.y + W[2] * sh[2] * n.z;
  idiff = vec3(0.8) * e;
  gl_Position = mc * pv;
}
