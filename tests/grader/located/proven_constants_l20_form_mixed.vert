// expect: term_mismatch @ vec3 t20 = c3 * sh[6] * (3.0 * n.z * n.z - 1.0);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8);
void main(void)
{
  float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;
  vec3 n = normalize((mg * nv).xyz);
  vec3 t20 = c3 * sh[6] * (3.0 * n.z * n.z - 1.0);
  vec3 rest = c1 * sh[8] * (n.x * n.x - n.y * n.y) + c4 * sh[0] - c5 * sh[6]
            + 2.0 * c1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
            + 2.0 * c2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  idiff = kdiff * (t20 + rest);
  gl_Position = mc * pv;
}
