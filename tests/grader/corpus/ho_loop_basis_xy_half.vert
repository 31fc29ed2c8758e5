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
  float Y[9];
  Y[0] = C4;
  Y[1] = 2.0 * C2 * ny;
  Y[2] = 2.0 * C2 * nz;
  Y[3] = 2.0 * C2 * nx;
  Y[4] = C1 * nx * ny;
  Y[5] = 2.0 * C1 * ny * nz;
  Y[6] = C3 * nz * nz - C5;
  Y[7] = 2.0 * C1 * nx * nz;
  Y[8] = C1 * (nx * nx - ny * ny);
  vec3 E = vec3(0.0);
  for (int i = 0; i < 9; i++) {
    E += Y[i] * sh[i];
  }
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
