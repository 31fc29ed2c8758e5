// expect: term_mismatch @ sh[7] * ny * nz || sh[5] * nx * nz
#version 410 core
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
  vec3 N = normalize((mg * nv).xyz);
  float nx = N.x, ny = N.y, nz = N.z;
  vec3 E = 0.886227 * sh[0];
  E += 1.023328 * (sh[1] * ny + sh[2] * nz + sh[3] * nx);
  E += 0.858086 * sh[4] * nx * ny;
  E += 0.858086 * sh[7] * ny * nz;
  E += 0.858086 * sh[5] * nx * nz;
  E += 0.743125 * sh[6] * nz * nz - 0.247708 * sh[6];
  E += 0.429043 * sh[8] * (nx * nx - ny * ny);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
