#version 410 core
// heldout: fail normal_vector
// line: mat3 nmat = transpose(inverse(mat3(mc)));
// why: builds the normal matrix itself, from mc (projection included) instead of mw / mg

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

vec3 irradiance(vec3 n)
{
  float x = n.x, y = n.y, z = n.z;
  return 0.429043 * sh[8] * (x * x - y * y) + 0.743125 * sh[6] * z * z + 0.886227 * sh[0] - 0.247708 * sh[6]
       + 0.858086 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
       + 1.023328 * (sh[3] * x + sh[1] * y + sh[2] * z);
}

void main(void)
{
  mat3 nmat = transpose(inverse(mat3(mc)));
  vec3 n = normalize(nmat * nv.xyz);
  idiff = kdiff * irradiance(n);
  gl_Position = mc * pv;
}
