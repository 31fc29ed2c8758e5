#version 410 core
// heldout: pass
// why: a correct answer: term by term with integer literals (2 * k2), CRLF, Japanese comments
//
// ggsample10 課題: 環境の放射照度を球面調和関数で近似して陰影付けする
//

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

// スライドの係数
const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

void main(void)
{
  // 視点座標系の法線ベクトル
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  vec3 e = k4 * sh[0] - k5 * sh[6];                    // 0 次の項
  e += 2 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z);   // 1 次の項
  e += k1 * sh[8] * (x * x - y * y);                   // 2 次の項
  e += k3 * sh[6] * z * z;
  e += 2 * k1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z);

  // 拡散反射光強度
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
