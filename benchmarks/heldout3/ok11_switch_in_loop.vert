#version 410 core
// heldout: pass
// why: a loop over the nine coefficients with a switch giving each one's weighted basis value; every case breaks and a default covers the rest.

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

float weight(int i, vec3 n)
{
  const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
  float w;
  switch (i)
  {
    case 0:  w = k4;                            break;
    case 1:  w = 2.0 * k2 * n.y;                break;
    case 2:  w = 2.0 * k2 * n.z;                break;
    case 3:  w = 2.0 * k2 * n.x;                break;
    case 4:  w = 2.0 * k1 * n.x * n.y;          break;
    case 5:  w = 2.0 * k1 * n.y * n.z;          break;
    case 6:  w = k3 * n.z * n.z - k5;           break;
    case 7:  w = 2.0 * k1 * n.x * n.z;          break;
    case 8:  w = k1 * (n.x * n.x - n.y * n.y);  break;
    default: w = 0.0;                           break;
  }
  return w;
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = vec3(0.0);
  for (int i = 0; i < 9; i++)
    e += weight(i, n) * sh[i];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
