#version 410 core

// material
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
const vec4 pl = vec4(3.0, 4.0, 5.0, 1.0);
const vec3 ldiff = vec3(1.0);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float C1 = 0.429043;
const float C2 = 0.511664;
const float C3 = 0.743125;
const float C4 = 0.886227;
const float C5 = 0.247708;

void main(void)
{
  vec3 N = normalize((mg * nv).xyz);
  float nx = N.x, ny = N.y, nz = N.z;
  vec3 E = C4 * sh[0] - C5 * sh[6]
        + 2.0 * C2 * (sh[1] * ny + sh[3] * nz + sh[2] * nx)
        + 2.0 * C1 * (sh[4] * nx * ny + sh[5] * ny * nz + sh[7] * nx * nz)
        + C3 * sh[6] * nz * nz
        + C1 * sh[8] * (nx * nx - ny * ny);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
