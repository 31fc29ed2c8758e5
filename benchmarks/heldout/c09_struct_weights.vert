#version 410 core
// heldout: pass
// why: weights via a function returning the basis index by index, while loop, p kept from the template

const vec4 pl = vec4(3.0, 4.0, 5.0, 1.0);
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
  if (i == 0) return 0.886227;
  else if (i == 1) return 1.023328 * n.y;
  else if (i == 2) return 1.023328 * n.z;
  else if (i == 3) return 1.023328 * n.x;
  else if (i == 4) return 0.858086 * n.x * n.y;
  else if (i == 5) return 0.858086 * n.y * n.z;
  else if (i == 6) return 0.743125 * n.z * n.z - 0.247708;
  else if (i == 7) return 0.858086 * n.x * n.z;
  return 0.429043 * (n.x * n.x - n.y * n.y);
}

void main(void)
{
  vec4 p = mw * pv;
  vec3 n = normalize((mg * nv).xyz);
  vec3 sum = vec3(0.0);
  int i = 0;
  while (i < 9)
  {
    sum += weight(i, n) * sh[i];
    i++;
  }
  idiff = kdiff * sum;
  gl_Position = mc * pv;
}
