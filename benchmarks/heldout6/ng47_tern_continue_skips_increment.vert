#version 410 core
// heldout: fail loop_limit
// line: if (i == 6) continue; | while (i < 9)
// why: continue at i == 6 jumps over i++: the while loop never ends
//
// ggsample10: weight and basis of each coefficient from small helper functions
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

float weight(int i)
{
  return i == 0 ? k4
       : i < 4  ? 2.0 * k2
       : i == 6 ? k3
       : i == 8 ? k1
       :          2.0 * k1;
}

float basis(int i, vec3 n)
{
  if (i == 0) return 1.0;
  if (i == 1) return n.y;
  if (i == 2) return n.z;
  if (i == 3) return n.x;
  if (i == 4) return n.x * n.y;
  if (i == 5) return n.y * n.z;
  if (i == 6) return n.z * n.z;
  if (i == 7) return n.x * n.z;
  return n.x * n.x - n.y * n.y;
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = vec3(0.0);
  int i = 0;
  while (i < 9)
  {
    if (i == 6) continue;   // L20 is added below with its k5 part
    e += weight(i) * basis(i, n) * sh[i];
    i++;
  }
  e += (k3 * n.z * n.z - k5) * sh[6];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
