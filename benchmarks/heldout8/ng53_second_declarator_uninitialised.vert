#version 410 core
// heldout: fail uninitialized_read
// line: vec3 b1 = vec3(0.0), b2;
// why: in one declaration only the first sum is set to zero; b2 += ... starts from an undefined value

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float K1 = 0.429043;
const float K2 = 0.511664;
const float K3 = 0.743125;
const float K4 = 0.886227;
const float K5 = 0.247708;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float lin[3] = float[3](n.y, n.z, n.x);
  float crs[3] = float[3](n.x * n.y, n.y * n.z, n.z * n.x);

  vec3 b0 = K4 * sh[0];
  vec3 b1 = vec3(0.0), b2;
  for (int i = 0; i < 3; i++)
  {
    b1 += 2.0 * K2 * lin[i] * sh[1 + i];
  }
  b2 += 2.0 * K1 * (crs[0] * sh[4] + crs[1] * sh[5] + crs[2] * sh[7]);
  b2 += K3 * sh[6] * n.z * n.z - K5 * sh[6];
  b2 += K1 * sh[8] * (n.x * n.x - n.y * n.y);

  idiff = kdiff * (b0 + b1 + b2);
  gl_Position = mc * pv;
}
