#version 410 core
// heldout: pass
// why: one scalar formula per colour channel in a for loop of three passes, writing idiff[c]
//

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
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  for (int c = 0; c < 3; ++c)
  {
    float L00 = sh[0][c], L1m1 = sh[1][c], L10 = sh[2][c], L11 = sh[3][c];
    float L2m2 = sh[4][c], L2m1 = sh[5][c], L20 = sh[6][c], L21 = sh[7][c], L22 = sh[8][c];
    float E = 0.429043 * L22 * (x * x - y * y) + 0.743125 * L20 * z * z + 0.886227 * L00 - 0.247708 * L20
            + 2.0 * 0.429043 * (L2m2 * x * y + L21 * x * z + L2m1 * y * z)
            + 2.0 * 0.511664 * (L11 * x + L1m1 * y + L10 * z);
    idiff[c] = kdiff[c] * E;
  }

  gl_Position = mc * pv;
}
