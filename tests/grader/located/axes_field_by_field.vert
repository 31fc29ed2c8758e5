// expect: normal_vector @ N.x = m.z;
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
  vec3 m = normalize((mg * nv).xyz);
  vec3 N;
  N.x = m.z;
  N.y = m.y;
  N.z = m.z;
  vec3 E = 0.886227 * sh[0] - 0.247708 * sh[6]
         + 1.023328 * (sh[3] * N.x + sh[1] * N.y + sh[2] * N.z)
         + 0.858086 * (sh[4] * N.x * N.y + sh[5] * N.y * N.z + sh[7] * N.x * N.z)
         + 0.743125 * sh[6] * N.z * N.z + 0.429043 * sh[8] * (N.x * N.x - N.y * N.y);
  idiff = vec3(0.8, 0.8, 0.8) * E;
  gl_Position = mc * pv;
}
