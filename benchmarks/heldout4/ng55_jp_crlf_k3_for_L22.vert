#version 410 core
// heldout: fail term_mismatch
// line: vec3 e22 = k3 * sh[8]
// why: CRLF, Japanese comments; the L22 term weighted by k3 instead of k1
//
// 環境光の放射照度（球面調和関数近似）

// 拡散反射係数
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

// 頂点属性
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

// 変換行列
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;

// 係数
uniform vec3 sh[10];

out vec3 idiff;

// 論文の定数
const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

void main(void)
{
  // 法線
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  // 2 次の項
  vec3 e22 = k3 * sh[8] * (x * x - y * y);
  vec3 e20 = k3 * sh[6] * z * z - k5 * sh[6];
  vec3 e2m = 2.0 * k1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z);
  // 1 次の項
  vec3 e1 = 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z);
  // 0 次の項
  vec3 e0 = k4 * sh[0];

  idiff = kdiff * (e0 + e1 + e20 + e22 + e2m);
  gl_Position = mc * pv;
}
