#version 150 core
#extension GL_ARB_explicit_attrib_location : enable
// heldout: pass
// why: the old template's header, mat3 normal, other names

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  vec3 N = normalize(mat3(mg) * nv.xyz);
  vec3 col = vec3(0.886227) * sh[0];
  col -= 0.247708 * sh[6];
  col += 1.023328 * (N.x * sh[3] + N.y * sh[1] + N.z * sh[2]);
  col += 0.743125 * N.z * N.z * sh[6];
  col += 0.429043 * (N.x * N.x - N.y * N.y) * sh[8];
  col += 0.858086 * (N.x * N.y * sh[4] + N.y * N.z * sh[5] + N.x * N.z * sh[7]);
  idiff = 0.8 * col;
  gl_Position = mc * pv;
}
