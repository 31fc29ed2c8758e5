#version 410 core
// heldout: fail channel_mismatch
// line: E += w[i] * sh[i].brg;
// why: a weighted-basis loop that reads each coefficient through a .brg swizzle (meant as "rgb"): every channel takes another channel's coefficients
//

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  float w[9];
  w[0] = k4;
  w[1] = 2.0 * k2 * y;
  w[2] = 2.0 * k2 * z;
  w[3] = 2.0 * k2 * x;
  w[4] = 2.0 * k1 * x * y;
  w[5] = 2.0 * k1 * y * z;
  w[6] = k3 * z * z - k5;
  w[7] = 2.0 * k1 * x * z;
  w[8] = k1 * (x * x - y * y);

  vec3 E = vec3(0.0);
  for (int i = 0; i < 9; ++i)
    E += w[i] * sh[i].brg;

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
