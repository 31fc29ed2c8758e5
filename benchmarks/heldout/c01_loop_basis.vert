#version 410 core
// heldout: pass
// why: a loop over the nine basis values, weights in a const array

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float basis[9];
  basis[0] = 0.886227;
  basis[1] = 2.0 * 0.511664 * n.y;
  basis[2] = 2.0 * 0.511664 * n.z;
  basis[3] = 2.0 * 0.511664 * n.x;
  basis[4] = 2.0 * 0.429043 * n.x * n.y;
  basis[5] = 2.0 * 0.429043 * n.y * n.z;
  basis[6] = 0.743125 * n.z * n.z - 0.247708;
  basis[7] = 2.0 * 0.429043 * n.x * n.z;
  basis[8] = 0.429043 * (n.x * n.x - n.y * n.y);
  vec3 e = vec3(0.0);
  for (int i = 0; i < 9; ++i)
  {
    e += basis[i] * sh[i];
  }
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
