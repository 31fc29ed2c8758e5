#version 410 core
// heldout: pass
// why: weights and basis values in two arrays of nine, summed from the last index down to 0; the k5 term starts the sum; Japanese comments.
//
// 環境の放射照度を球面調和関数で近似する（Ramamoorthi & Hanrahan 2001）

// 材質
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

// 頂点属性
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

// 変換行列
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;

// 球面調和関数の係数
uniform vec3 sh[10];

// フラグメントシェーダへ
out vec3 idiff;

// 係数 k1〜k5（スライドより）
const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

// sh[i] にかかる重み（sh[i] の順番）
const float w[9] = float[9](k4, 2.0 * k2, 2.0 * k2, 2.0 * k2, 2.0 * k1, 2.0 * k1, k3, 2.0 * k1, k1);

void main(void)
{
  // 視点座標系の法線
  vec3 n = normalize((mg * nv).xyz);

  // 基底関数の値（これも sh[i] の順番）
  float b[9] = float[9](1.0, n.y, n.z, n.x,
                        n.x * n.y, n.y * n.z, n.z * n.z, n.x * n.z,
                        n.x * n.x - n.y * n.y);

  // 定数項 -k5 L20 から始めて後ろから足していく
  vec3 e = -k5 * sh[6];
  for (int i = 8; i >= 0; --i)
  {
    e += w[i] * b[i] * sh[i];
  }

  idiff = kdiff * e;
  gl_Position = mc * pv;
}
