#version 410 core
// heldout: fail nonlinear
// line: E = abs(E);
// why: "negative light is not physical" so abs() is taken of the irradiance (Japanese comment)

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 E = 0.429043 * sh[8] * (x * x - y * y) + 0.743125 * sh[6] * z * z + 0.886227 * sh[0] - 0.247708 * sh[6]
         + 0.858086 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 1.023328 * (sh[3] * x + sh[1] * y + sh[2] * z);
  E = abs(E);   // 負の光はありえないので絶対値をとる
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
