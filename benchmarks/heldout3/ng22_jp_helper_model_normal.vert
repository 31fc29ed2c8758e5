#version 410 core
// heldout: fail normal_space
// line: return normalize(nv.xyz);
// why: a helper returns the normal for the formula, but from the model-space attribute without the normal matrix mg; Japanese comments.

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

// フラグメントシェーダに送る拡散反射光強度
out vec3 idiff;

// 放射照度の計算に使う単位法線ベクトル
vec3 unitNormal()
{
  return normalize(nv.xyz);
}

void main(void)
{
  const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;

  vec3 n = unitNormal();

  // 式 (13)
  vec3 e = k1 * sh[8] * (n.x * n.x - n.y * n.y) + k3 * sh[6] * n.z * n.z + k4 * sh[0] - k5 * sh[6]
         + 2.0 * k1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
         + 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);

  idiff = kdiff * e;
  gl_Position = mc * pv;
}
