#version 410 core
// heldout: fail compile_error
// line: idiff = kdiff * E;
// why: the irradiance declared as e, used as E (GLSL is case sensitive)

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
  vec3 e = 0.886227 * sh[0] - 0.247708 * sh[6]
         + 0.743125 * sh[6] * n.z * n.z + 0.429043 * sh[8] * (n.x * n.x - n.y * n.y)
         + 0.858086 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
         + 1.023328 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
