#version 410 core
// heldout: fail term_mismatch
// line: 0.743125 * sh[6] * n.z
// why: the L20 term multiplied by z once, not z^2
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw, mc, mg;
uniform vec3 sh[10];
out vec3 idiff;
void main()
{
  vec3 n = normalize((mg * nv).xyz);
  idiff = vec3(0.8) * (0.886227 * sh[0] + 1.023328 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z)
        + 0.429043 * sh[8] * (n.x * n.x - n.y * n.y) + 0.743125 * sh[6] * n.z
        - 0.247708 * sh[6] + 0.858086 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z));
  gl_Position = mc * pv;
}
