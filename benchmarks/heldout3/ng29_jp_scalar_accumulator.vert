#version 410 core
// heldout: fail channel_mismatch
// line: E += w[i] * Y[i] * sh[i].x;
// debatable: the declaration `float E` is the other half of the mistake (the .x was added to make the float sum compile)
// why: the sum kept as a float with .x on each coefficient, so every channel shows the red irradiance (a grey picture); Japanese comments.

// 材質
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

void main(void)
{
  // 法線
  vec3 n = normalize((mg * nv).xyz);

  // 重み（k1〜k5 をまとめたもの）
  float w[9] = float[9](0.886227, 1.023328, 1.023328, 1.023328, 0.858086, 0.858086, 0.743125, 0.858086, 0.429043);
  // 基底
  float Y[9] = float[9](1.0, n.y, n.z, n.x, n.x * n.y, n.y * n.z, n.z * n.z, n.x * n.z, n.x * n.x - n.y * n.y);

  // 放射照度（コンパイルが通らなかったので .x を付けた）
  float E = -0.247708 * sh[6].x;
  for (int i = 0; i < 9; ++i)
    E += w[i] * Y[i] * sh[i].x;

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
