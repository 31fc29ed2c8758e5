#version 410 core
// heldout: fail compile_error
// line: if (!gl_FrontFacing) n = -n;
// why: gl_FrontFacing exists only in the fragment shader
//
// ggsample10: the basis filled by a helper through an out parameter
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

void basis(in vec3 n, out float Y[9])
{
  Y[0] = 1.0;
  Y[1] = n.y;
  Y[2] = n.z;
  Y[3] = n.x;
  Y[4] = n.x * n.y;
  Y[5] = n.y * n.z;
  Y[6] = n.z * n.z;
  Y[7] = n.x * n.z;
  Y[8] = n.x * n.x - n.y * n.y;
}

const float A[9] = float[9](k4, 2.0 * k2, 2.0 * k2, 2.0 * k2, 2.0 * k1, 2.0 * k1, k3, 2.0 * k1, k1);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  if (!gl_FrontFacing) n = -n;   // two-sided
  float Y[9];
  basis(n, Y);
  vec3 e = -k5 * sh[6];
  for (int i = 0; i < 9; i++)
    e += A[i] * Y[i] * sh[i];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
