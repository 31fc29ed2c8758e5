#version 410 core
// heldout: pass
// why: squares written with pow (GLSL leaves pow of a negative base undefined: a warning at most, not an error)

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 n2 = vec3(pow(n.x, 2.0), pow(n.y, 2.0), pow(n.z, 2.0));
  vec3 E = 0.429043 * sh[8] * (n2.x - n2.y)
         + 0.743125 * sh[6] * n2.z
         + 0.886227 * sh[0]
         - 0.247708 * sh[6]
         + 2 * 0.429043 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
         + 2 * 0.511664 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
