#version 410 core
// heldout: fail point_light_term
// line: idiff = max(dot(n, l), 0.0) * kdiff * ldiff;
// why: the light colour ldiff is replaced by the irradiance, but the template's max(dot(n, l), 0) stays in the output line

// 光源
const vec4 pl = vec4(3.0, 4.0, 5.0, 1.0);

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

// ラスタライザに送る拡散反射光強度
out vec3 idiff;

void main(void)
{
  vec4 p = mw * pv;
  vec3 n = normalize((mg * nv).xyz);
  vec3 l = normalize((pl * p.w - p * pl.w).xyz);

  // 環境の放射照度を光源の色として使う
  vec3 ldiff = 0.429043 * sh[8] * (n.x * n.x - n.y * n.y)
             + 0.743125 * sh[6] * n.z * n.z
             + 0.886227 * sh[0] - 0.247708 * sh[6]
             + 2.0 * 0.429043 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
             + 2.0 * 0.511664 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);

  idiff = max(dot(n, l), 0.0) * kdiff * ldiff;
  gl_Position = mc * pv;
}
