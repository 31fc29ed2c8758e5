#version 410 core
// heldout: pass
// why: a helper returns the three bands through out parameters, main adds them; the normal from mat3(mg) on a vec3.

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

void bands(in vec3 n, out vec3 b0, out vec3 b1, out vec3 b2)
{
  b0 = 0.886227 * sh[0] - 0.247708 * sh[6];
  b1 = 1.023328 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  b2 = 0.429043 * (sh[8] * (n.x * n.x - n.y * n.y)
                   + 2.0 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z))
     + 0.743125 * sh[6] * n.z * n.z;
}

void main(void)
{
  vec3 n = normalize(mat3(mg) * nv.xyz);
  vec3 b0, b1, b2;
  bands(n, b0, b1, b2);
  idiff = kdiff * (b0 + b1 + b2);
  gl_Position = mc * pv;
}
