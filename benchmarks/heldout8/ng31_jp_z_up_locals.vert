#version 410 core
// heldout: fail normal_vector
// line: float y = n.z;
// why: the student takes z as "up" (Z-up habit from a modelling tool) and reads y and z exchanged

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
  // 法線ベクトル (視点座標系)
  vec3 n = normalize((mg * nv).xyz);

  // 上方向を z とする
  float x = n.x;
  float y = n.z;
  float z = n.y;

  // 放射照度
  vec3 E = 0.429043 * sh[8] * (x * x - y * y) + 0.743125 * sh[6] * z * z
         + 0.886227 * sh[0] - 0.247708 * sh[6]
         + 2.0 * 0.429043 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 2.0 * 0.511664 * (sh[3] * x + sh[1] * y + sh[2] * z);

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
