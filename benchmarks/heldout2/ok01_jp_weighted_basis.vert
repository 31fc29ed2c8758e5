#version 410 core
// heldout: pass
// why: 定数を畳み込んだ基底の配列をループで足す (the constants folded into a basis array, summed in a loop)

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

void main(void)
{
  // 視点座標系の法線ベクトル
  vec3 n = normalize((mg * nv).xyz);

  // 係数を掛けた基底関数 (Ramamoorthi & Hanrahan 2001)
  float w[9];
  w[0] = 0.886227;                            // k4
  w[1] = 2.0 * 0.511664 * n.y;                // 2 k2 y
  w[2] = 2.0 * 0.511664 * n.z;                // 2 k2 z
  w[3] = 2.0 * 0.511664 * n.x;                // 2 k2 x
  w[4] = 2.0 * 0.429043 * n.x * n.y;          // 2 k1 xy
  w[5] = 2.0 * 0.429043 * n.y * n.z;          // 2 k1 yz
  w[6] = 0.743125 * n.z * n.z - 0.247708;     // k3 z^2 - k5
  w[7] = 2.0 * 0.429043 * n.x * n.z;          // 2 k1 xz
  w[8] = 0.429043 * (n.x * n.x - n.y * n.y);  // k1 (x^2 - y^2)

  // 放射照度
  vec3 e = vec3(0.0);
  for (int i = 0; i < 9; ++i)
  {
    e += w[i] * sh[i];
  }

  idiff = kdiff * e;
  gl_Position = mc * pv;
}
