#version 410 core
// heldout: pass
// why: a counted while loop over the nine coefficients with an index table for the basis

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
  vec3 nrm = normalize((mg * vec4(nv.xyz, 0.0)).xyz);
  // basis functions: 1, y, z, x, xy, yz, z^2, xz, x^2 - y^2
  float Y[9];
  Y[0] = 1.0;
  Y[1] = nrm.y; Y[2] = nrm.z; Y[3] = nrm.x;
  Y[4] = nrm.x * nrm.y; Y[5] = nrm.y * nrm.z; Y[6] = nrm.z * nrm.z;
  Y[7] = nrm.x * nrm.z; Y[8] = nrm.x * nrm.x - nrm.y * nrm.y;

  const int band[9] = int[9](0, 1, 1, 1, 2, 2, 3, 2, 4);
  const float w[5] = float[5](0.886227, 1.023328, 0.858086, 0.743125, 0.429043);

  vec3 total = vec3(0.0);
  int i = 0;
  while (i < 9)
  {
    total += w[band[i]] * Y[i] * sh[i];
    i++;
  }
  total -= 0.247708 * sh[6];

  idiff = kdiff * total;
  gl_Position = mc * pv;
}
