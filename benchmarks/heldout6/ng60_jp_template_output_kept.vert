#version 410 core
// heldout: fail template_unchanged
// line: idiff = max(dot(n, l), 0.0) * kdiff * ldiff;
// why: the irradiance is computed but the template's output line was left: the colour is still the point light's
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

// point light of the template, kept
const vec4 pl = vec4(3.0, 4.0, 5.0, 1.0);
const vec3 ldiff = vec3(1.0, 1.0, 1.0);

// スライドの係数
const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

void main(void)
{
  // 視点座標系の法線ベクトル
  vec4 p = mw * pv;
  vec3 n = normalize((mg * nv).xyz);
  vec3 l = normalize((pl * p.w - p * pl.w).xyz);
  float x = n.x, y = n.y, z = n.z;

  vec3 e = k4 * sh[0] - k5 * sh[6];                    // 0 次の項
  e += 2 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z);   // 1 次の項
  e += k1 * sh[8] * (x * x - y * y);                   // 2 次の項
  e += k3 * sh[6] * z * z;
  e += 2 * k1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z);

  // 拡散反射光強度
  idiff = max(dot(n, l), 0.0) * kdiff * ldiff;
  gl_Position = mc * pv;
}
