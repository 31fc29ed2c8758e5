#version 410 core
// heldout: pass
// why: a correct answer: one helper per band chosen by early returns, summed by a counted while loop
//
// ggsample10: one helper per band, chosen by early returns; main sums the bands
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

vec3 bandTerm(int l, vec3 n)
{
  if (l == 0)
    return k4 * sh[0] - k5 * sh[6];
  if (l == 1)
    return 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  vec3 d = k1 * sh[8] * (n.x * n.x - n.y * n.y) + k3 * sh[6] * n.z * n.z;
  return d + 2.0 * k1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = vec3(0.0);
  int l = 0;
  while (l < 3)
  {
    e += bandTerm(l, n);
    l++;
  }
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
