#version 410 core
// heldout: pass
// why: the slide's formula typed literally with k1..k5 as const globals, Japanese comments
//
// 課題10: 球面調和関数による環境光の放射照度
//

// 材質
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

// 定数 (スライドより)
const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;

// 係数 sh[0] = L00 ... sh[8] = L22
uniform vec3 sh[10];

out vec3 idiff;

void main(void)
{
  // 視点座標系の法線
  vec3 n = normalize((mg * nv).xyz);

  // 放射照度
  vec3 E = k1 * sh[8] * (n.x * n.x - n.y * n.y)
         + k3 * sh[6] * n.z * n.z
         + k4 * sh[0]
         - k5 * sh[6]
         + 2.0 * k1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
         + 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
