// expect: normal_vector @ float nz = v.y;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

vec3 irradiance(vec3 v)
{
  float nx = v.x;
  float ny = v.y;
  float nz = v.y;
  return 0.886227 * sh[0] - 0.247708 * sh[6]
       + 1.023328 * (sh[3] * nx + sh[1] * ny + sh[2] * nz)
       + 0.858086 * (sh[4] * nx * ny + sh[5] * ny * nz + sh[7] * nx * nz)
       + 0.743125 * sh[6] * nz * nz + 0.429043 * sh[8] * (nx * nx - ny * ny);
}

void main(void)
{
  idiff = vec3(0.8) * irradiance(normalize((mg * nv).xyz));
  gl_Position = mc * pv;
}
