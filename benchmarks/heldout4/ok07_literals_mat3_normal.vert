#version 410 core
// heldout: pass
// why: numbers typed straight into the expression, normal through mat3(mg), no named constants
//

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
  vec3 N = normalize(mat3(mg) * nv.xyz);
  idiff = kdiff * (0.429043 * sh[8] * (N.x * N.x - N.y * N.y) + 0.743125 * sh[6] * N.z * N.z + 0.886227 * sh[0] - 0.247708 * sh[6] + 2.0 * 0.429043 * (sh[4] * N.x * N.y + sh[7] * N.x * N.z + sh[5] * N.y * N.z) + 2.0 * 0.511664 * (sh[3] * N.x + sh[1] * N.y + sh[2] * N.z));
  gl_Position = mc * pv;
}
