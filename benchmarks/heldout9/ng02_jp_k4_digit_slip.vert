#version 410 core
// heldout: fail term_mismatch
// line: float k4 = 0.866227;
// why: k4 typed 0.866227 for 0.886227 (local constants, Japanese comments)
//
// 環境マッピング (拡散反射)
//
const vec3 kdiff = vec3(0.8, 0.8, 0.8);   // 拡散反射係数

layout (location = 0) in vec4 pv;          // 頂点位置
layout (location = 1) in vec4 nv;          // 頂点法線

uniform mat4 mw;                           // モデルビュー変換行列
uniform mat4 mc;                           // クリッピング座標系への変換行列
uniform mat4 mg;                           // 法線ベクトルの変換行列
uniform vec3 sh[10];                       // 球面調和関数の係数

out vec3 idiff;                            // 拡散反射光強度

void main(void)
{
  // 定数
  float k1 = 0.429043;
  float k2 = 0.511664;
  float k3 = 0.743125;
  float k4 = 0.866227;
  float k5 = 0.247708;

  // 法線ベクトル
  vec3 n = normalize((mg * nv).xyz);

  // 放射照度
  vec3 e = k1 * sh[8] * (n.x * n.x - n.y * n.y) + k3 * sh[6] * n.z * n.z + k4 * sh[0] - k5 * sh[6]
    + 2.0 * k1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
    + 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);

  idiff = kdiff * e;
  gl_Position = mc * pv;
}
