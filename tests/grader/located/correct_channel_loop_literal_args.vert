// expect: pass
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

float one(vec3 n, float a, float b, float c, float d, float e, float f, float g, float h, float i)
{
  return 0.886227 * a + 1.023328 * (b * n.y + c * n.z + d * n.x)
       + 0.858086 * (e * n.x * n.y + f * n.y * n.z + h * n.x * n.z)
       + 0.743125 * g * n.z * n.z - 0.247708 * g + 0.429043 * i * (n.x * n.x - n.y * n.y);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 E = vec3(0.0);
  for (int c = 0; c < 3; ++c)
    E[c] = one(n, sh[0][c], sh[1][c], sh[2][c], sh[3][c], 1.0 * sh[4][c], sh[5][c], sh[6][c], sh[7][c], sh[8][c]);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
