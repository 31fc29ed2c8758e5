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

// Ramamoorthi & Hanrahan の行列形式 E(n) = n^T M n, n = (x, y, z, 1)
mat4 shmatrix(int c)
{
  const float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;
  return mat4(
    c1 * sh[8][c],  c1 * sh[4][c], c1 * sh[7][c], c2 * sh[3][c],
    c1 * sh[4][c], -c1 * sh[8][c], c1 * sh[5][c], c2 * sh[1][c],
    c1 * sh[7][c],  c1 * sh[5][c], c3 * sh[6][c], c2 * sh[2][c],
    c2 * sh[3][c],  c2 * sh[1][c], c2 * sh[2][c], c4 * sh[0][c] - c5 * sh[6][c]);
}

void main(void)
{
  vec4 n = vec4(normalize((mg * nv).xyz), 1.0);
  vec3 e = vec3(dot(n, shmatrix(0) * n), dot(n, shmatrix(1) * n), dot(n, shmatrix(2) * n));
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
