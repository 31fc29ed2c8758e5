#version 410 core
// heldout: fail term_mismatch
// line: const float k5 = -0.247708;
// debatable: the line that subtracts it (`- k5 * sh[6]`) is where the two minus signs meet; the label wants the definition, which is not the slide's value
// why: the student gave k5 its minus sign in the definition and then also subtracted the term as on the slide: -k5 L20 becomes +k5 L20.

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

// 拡散反射光強度
out vec3 idiff;

// 定数（k5 の項は引き算なのでマイナス）
const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = -0.247708;

void main(void)
{
  // 法線ベクトル
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  // 放射照度
  vec3 e = k1 * sh[8] * (x * x - y * y) + k3 * sh[6] * z * z + k4 * sh[0] - k5 * sh[6]
         + 2.0 * k1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z);

  idiff = kdiff * e;
  gl_Position = mc * pv;
}
