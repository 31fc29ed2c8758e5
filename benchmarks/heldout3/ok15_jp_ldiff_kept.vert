#version 410 core
// heldout: pass
// why: the template's light colour ldiff = (1, 1, 1) kept as a factor of the result (kdiff * ldiff * E equals kdiff * E); Japanese comments; helper named after the slide.

// 光源の色（点光源はもう使わないが色は残す）
const vec3 ldiff = vec3(1.0, 1.0, 1.0);

// 材質の拡散反射係数
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;

// 環境の球面調和関数係数 sh[0] = L00, sh[1] = L1-1, ... sh[8] = L22
uniform vec3 sh[10];

out vec3 idiff;

// 放射照度 E(n)（Ramamoorthi & Hanrahan の式 13）
vec3 E(vec3 n)
{
  const float k1 = 0.429043;
  const float k2 = 0.511664;
  const float k3 = 0.743125;
  const float k4 = 0.886227;
  const float k5 = 0.247708;

  // 二次の項
  vec3 q = k1 * sh[8] * (n.x * n.x - n.y * n.y) + k3 * sh[6] * n.z * n.z
         + 2.0 * k1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);
  // 一次の項
  vec3 l = 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  // 定数項
  vec3 c = k4 * sh[0] - k5 * sh[6];

  return q + l + c;
}

void main(void)
{
  // 視点座標系での法線ベクトル
  vec3 n = normalize((mg * nv).xyz);

  // 拡散反射光強度
  idiff = kdiff * ldiff * E(n);

  gl_Position = mc * pv;
}
