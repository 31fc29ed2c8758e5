// expect: term_mismatch @ 0.89 * sh[0] || 1.0 * (sh[1] || 0.86 * (sh[4] || 0.74 * sh[6] || 0.43 * sh[8]
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
void main()
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = 0.89 * sh[0]
         + 1.0 * (sh[1] * n.y + sh[2] * n.z + sh[3] * n.x)
         + 0.86 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z)
         + 0.74 * sh[6] * n.z * n.z - 0.25 * sh[6]
         + 0.43 * sh[8] * (n.x * n.x - n.y * n.y);
  idiff = vec3(0.8) * e;
  gl_Position = mc * pv;
}
