#version 410 core
// heldout: fail term_mismatch
// line: e += A[i] * Y[i] * sh[0];
// why: in the loop over the nine coefficients the index is the literal 0, so every basis polynomial multiplies L00.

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
  float A[9] = float[9](k4, 2.0 * k2, 2.0 * k2, 2.0 * k2, 2.0 * k1, 2.0 * k1, k3, 2.0 * k1, k1);
  float Y[9] = float[9](1.0, n.y, n.z, n.x, n.x * n.y, n.y * n.z, n.z * n.z, n.x * n.z, n.x * n.x - n.y * n.y);

  vec3 e = -k5 * sh[6];
  for (int i = 0; i < 9; ++i)
  {
    e += A[i] * Y[i] * sh[0];
  }

  idiff = kdiff * e;
  gl_Position = mc * pv;
}
