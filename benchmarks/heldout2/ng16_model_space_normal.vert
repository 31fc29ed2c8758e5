#version 410 core
// heldout: fail normal_space
// line: vec3 N = normalize(nv.xyz);
// why: the model-space normal is used; the coefficients are in eye space, so it must go through mg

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
  // 法線ベクトル
  vec3 N = normalize(nv.xyz);

  // 放射照度
  vec3 E = 0.429043 * sh[8] * (N.x * N.x - N.y * N.y) + 0.743125 * sh[6] * N.z * N.z
         + 0.886227 * sh[0] - 0.247708 * sh[6]
         + 0.858086 * (sh[4] * N.x * N.y + sh[7] * N.x * N.z + sh[5] * N.y * N.z)
         + 1.023328 * (sh[3] * N.x + sh[1] * N.y + sh[2] * N.z);

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
