// expect: term_mismatch @ int order[9] = int[9](6, 8, 0, 4, 7, 5, 3, 1, 8);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

vec3 irr(vec3 n)
{
  int order[9] = int[9](6, 8, 0, 4, 7, 5, 3, 1, 8);
  float t[9];
  t[0] = 0.743125 * n.z * n.z - 0.247708;
  t[1] = 0.429043 * (n.x * n.x - n.y * n.y);
  t[2] = 0.886227;
  t[3] = 0.858086 * n.x * n.y;
  t[4] = 0.858086 * n.x * n.z;
  t[5] = 0.858086 * n.y * n.z;
  t[6] = 1.023328 * n.x;
  t[7] = 1.023328 * n.y;
  t[8] = 1.023328 * n.z;
  vec3 s = vec3(0.0);
  for (int a = 0; a < 9; a += 1)
    s += t[a] * sh[order[a]];
  return s;
}

void main(void)
{
  idiff = kdiff * irr(normalize((mg * nv).xyz));
  gl_Position = mc * pv;
}
