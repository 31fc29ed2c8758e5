#version 410 core
// heldout: fail term_mismatch
// line: e += k1 * sh[8] * (y * y - x * x);
// why: the L22 polynomial's sign turned round (y^2 - x^2)
//
// 環境マッピング 宿題
//
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

void main(void)
{
  const float k1 = 0.429043;   // c1
  const float k2 = 0.511664;   // c2
  const float k3 = 0.743125;   // c3
  const float k4 = 0.886227;   // c4
  const float k5 = 0.247708;   // c5

  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  vec3 e = vec3(0.0);
  e += k4 * sh[0];                                     // 定数項
  e += 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z); // 1次
  e += k1 * sh[8] * (y * y - x * x);                   // 2次
  e += k3 * sh[6] * z * z - k5 * sh[6];
  e += 2.0 * k1 * (sh[4] * x * y + sh[5] * y * z + sh[7] * x * z);

  idiff = kdiff * e;
  gl_Position = mc * pv;
}
