#version 410 core
// heldout: pass
// debatable: idiff is written one component at a time in a counted loop of 3 passes; every path writes all of it
// why: per-channel irradiance as a float function, the output filled component by component

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

float irr(int c, vec3 n)
{
  float x = n.x, y = n.y, z = n.z;
  return 0.429043 * sh[8][c] * (x * x - y * y) + 0.743125 * sh[6][c] * z * z
       + 0.886227 * sh[0][c] - 0.247708 * sh[6][c]
       + 2.0 * 0.429043 * (sh[4][c] * x * y + sh[7][c] * x * z + sh[5][c] * y * z)
       + 2.0 * 0.511664 * (sh[3][c] * x + sh[1][c] * y + sh[2][c] * z);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  for (int c = 0; c < 3; ++c)
    idiff[c] = kdiff[c] * irr(c, n);
  gl_Position = mc * pv;
}
