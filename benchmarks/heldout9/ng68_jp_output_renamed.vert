#version 410 core
// heldout: fail link_error
// line: out vec3 diffuse;
// debatable: Mesa links this vertex shader with the fixed fragment shader without complaint (only the capture of idiff fails); the label follows the section "Outputs never written" (an output not declared at all is link_error)
// why: the output renamed to a "clearer" name; the fixed fragment shader still reads idiff

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

// 分かりやすい名前に変更
out vec3 diffuse;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 e = 0.429043 * sh[8] * (x * x - y * y) + 0.743125 * sh[6] * z * z + 0.886227 * sh[0] - 0.247708 * sh[6]
         + 0.858086 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 1.023328 * (sh[3] * x + sh[1] * y + sh[2] * z);
  diffuse = kdiff * e;
  gl_Position = mc * pv;
}
