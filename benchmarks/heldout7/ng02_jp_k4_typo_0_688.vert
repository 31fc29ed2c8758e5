#version 410 core
// heldout: fail term_mismatch
// line: float k4 = 0.688227;
// why: k4 typed 0.688227 (8 and 6 mixed up): the L00 term is 22 % too dark
//
// 宿題10  環境光（球面調和関数）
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
  // 法線ベクトル
  vec3 n = normalize((mg * nv).xyz);

  // 定数
  float k1 = 0.429043;
  float k2 = 0.511664;
  float k3 = 0.743125;
  float k4 = 0.688227;
  float k5 = 0.247708;

  // 放射照度
  vec3 e = k4 * sh[0] - k5 * sh[6]
         + k1 * sh[8] * (n.x * n.x - n.y * n.y)
         + k3 * sh[6] * n.z * n.z
         + 2.0 * k1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
         + 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);

  idiff = kdiff * e;
  gl_Position = mc * pv;
}
