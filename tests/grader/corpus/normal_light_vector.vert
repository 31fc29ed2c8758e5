#version 410 core
//
// ggsample10.vert
//

// 光源
const vec4 pl = vec4(3.0, 4.0, 5.0, 1.0);
const vec3 ldiff = vec3(1.0, 1.0, 1.0);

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

// ラスタライザに送る頂点属性
out vec3 idiff;

void main(void)
{
  vec4 p = mw * pv;
  vec3 n = normalize((mg * nv).xyz);
  vec3 l = normalize((pl * p.w - p * pl.w).xyz);
  const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
  float x = l.x, y = l.y, z = l.z;
  vec3 e = k1 * sh[8] * (x * x - y * y) + k3 * sh[6] * z * z + k4 * sh[0] - k5 * sh[6]
         + 2.0 * k1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
