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
  vec3 t0 = C4 * sh[0];
  vec3 t1 = 2.0 * C2 * sh[1] * ny;
  vec3 t2 = 2.0 * C2 * sh[2] * nz;
  vec3 t3 = 2.0 * C2 * sh[3] * nx;
  vec3 t4 = 2.0 * C1 * sh[4] * nx * ny;
  vec3 t5 = 2.0 * C1 * sh[5] * ny * nz;
  vec3 t6 = sh[6] * (C3 * nz * nz - C5);
  vec3 t7 = 2.0 * C1 * sh[7] * nx * nz;
  vec3 t8 = C1 * sh[8] * (nx - ny) * (nx + ny);
  vec3 E = t0 + t1 + t2 + t3 + t4 + t5 + t6 + t7 + t8;
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
