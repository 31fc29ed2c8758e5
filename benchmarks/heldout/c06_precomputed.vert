#version 410 core
// heldout: pass
// why: products precomputed by hand to seven digits (2*k1, 2*k2)

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

const float A = 0.429043;   // k1
const float B = 0.858086;   // 2 k1
const float C = 1.023328;   // 2 k2
const float D = 0.743125;   // k3
const float F = 0.886227;   // k4
const float G = 0.247708;   // k5

void main(void)
{
  vec3 nrm = normalize((mg * nv).xyz);
  float x = nrm.x, y = nrm.y, z = nrm.z;
  vec3 irr = F * sh[0]
           + C * y * sh[1] + C * z * sh[2] + C * x * sh[3]
           + B * x * y * sh[4] + B * y * z * sh[5]
           + (D * z * z - G) * sh[6]
           + B * x * z * sh[7]
           + A * (x * x - y * y) * sh[8];
  idiff = irr * vec3(0.8, 0.8, 0.8);
  gl_Position = mc * pv;
}
