#version 410 core
// heldout: fail term_mismatch
// line: int l = i / 3;
// why: the band of coefficient i taken as i / 3 (it is 0 for i = 0, 1 for 1..3, 2 for 4..8)

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

const float weight[3] = float[3](3.141593, 2.094395, 0.785398);

float basis(int i, vec3 n)
{
  if (i == 0) return 0.282095;
  if (i == 1) return 0.488603 * n.y;
  if (i == 2) return 0.488603 * n.z;
  if (i == 3) return 0.488603 * n.x;
  if (i == 4) return 1.092548 * n.x * n.y;
  if (i == 5) return 1.092548 * n.y * n.z;
  if (i == 6) return 0.315392 * (3.0 * n.z * n.z - 1.0);
  if (i == 7) return 1.092548 * n.x * n.z;
  return 0.546274 * (n.x * n.x - n.y * n.y);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = vec3(0.0);
  for (int i = 0; i < 9; ++i)
  {
    int l = i / 3;
    e += weight[l] * basis(i, n) * sh[i];
  }
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
