#version 410 core
// heldout: pass
// why: L_lm named locals with Japanese comments, CRLF line ends
//
// 課題10: 球面調和関数による環境光の拡散反射
//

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
  // 視点座標系の法線
  vec3 n = normalize((mg * nv).xyz);

  // 係数 (スライドの名前)
  vec3 L00  = sh[0];
  vec3 L1m1 = sh[1];
  vec3 L10  = sh[2];
  vec3 L11  = sh[3];
  vec3 L2m2 = sh[4];
  vec3 L2m1 = sh[5];
  vec3 L20  = sh[6];
  vec3 L21  = sh[7];
  vec3 L22  = sh[8];

  // 定数
  float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;

  // 放射照度
  vec3 E = c1 * L22 * (n.x * n.x - n.y * n.y)
         + c3 * L20 * n.z * n.z
         + c4 * L00
         - c5 * L20
         + 2.0 * c1 * (L2m2 * n.x * n.y + L21 * n.x * n.z + L2m1 * n.y * n.z)
         + 2.0 * c2 * (L11 * n.x + L1m1 * n.y + L10 * n.z);

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
