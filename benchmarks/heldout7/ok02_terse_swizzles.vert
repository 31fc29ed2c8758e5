#version 410 core
// heldout: pass
// why: terse, swizzled products, all in one statement
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc, mg;
uniform vec3 sh[10];
out vec3 idiff;
void main()
{
  vec3 n = normalize((mg * nv).xyz), q = n * n, c = n.xyz * n.yzx; // c = (xy, yz, zx)
  idiff = vec3(0.8) * (0.429043 * sh[8] * (q.x - q.y) + 0.743125 * sh[6] * q.z + 0.886227 * sh[0] - 0.247708 * sh[6] + 0.858086 * (sh[4] * c.x + sh[5] * c.y + sh[7] * c.z) + 1.023328 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z));
  gl_Position = mc * pv;
}
