#version 410 core
// heldout: pass
// why: the slide's formula one term per temporary, Japanese comments (UTF-8)
//
// 課題 ggsample10：球面調和関数による環境光の放射照度

// 材質の拡散反射係数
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
  float x = n.x;
  float y = n.y;
  float z = n.z;

  // 定数
  float c1 = 0.429043;
  float c2 = 0.511664;
  float c3 = 0.743125;
  float c4 = 0.886227;
  float c5 = 0.247708;

  // 各項
  vec3 t22 = c1 * sh[8] * (x * x - y * y);
  vec3 t20 = c3 * sh[6] * z * z;
  vec3 t00 = c4 * sh[0];
  vec3 t5 = c5 * sh[6];
  vec3 tcross = 2.0 * c1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z);
  vec3 tlin = 2.0 * c2 * (sh[3] * x + sh[1] * y + sh[2] * z);

  // 放射照度
  vec3 e = t22 + t20 + t00 - t5 + tcross + tlin;

  idiff = kdiff * e;
  gl_Position = mc * pv;
}
