// expect: term_mismatch @ vec3 band2 = K1 * (l2m2 * n.x * n.y + l21 * n.x * n.z + l2m1 * n.y * n.z);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8);
// 係数を名前付きの変数に写してから計算する
const float K1 = 0.429043, K2 = 0.511664, K3 = 0.743125, K4 = 0.886227, K5 = 0.247708;
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 l00 = sh[0];
  vec3 l1m1 = sh[1], l10 = sh[2], l11 = sh[3];
  vec3 l2m2 = sh[4], l2m1 = sh[5], l20 = sh[6], l21 = sh[7], l22 = sh[8];
  vec3 band0 = K4 * l00 - K5 * l20;
  vec3 band1 = 2.0 * K2 * (l11 * n.x + l1m1 * n.y + l10 * n.z);
  vec3 band2 = K1 * (l2m2 * n.x * n.y + l21 * n.x * n.z + l2m1 * n.y * n.z);
  vec3 band2sq = K1 * l22 * (n.x * n.x - n.y * n.y) + K3 * l20 * n.z * n.z;
  idiff = kdiff * (band0 + band1 + band2 + band2sq);
  gl_Position = mc * pv;
}
