// expect: wrong_output @ idiff = w.z > 0.0 ?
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
  vec3 w = normalize((mg * nv).xyz);
  vec3 E = 0.886227 * sh[0] - 0.247708 * sh[6]
       + 1.023328 * (sh[3] * w.x + sh[1] * w.y + sh[2] * w.z)
       + 0.858086 * (sh[4] * w.x * w.y + sh[5] * w.y * w.z + sh[7] * w.x * w.z)
       + 0.743125 * sh[6] * w.z * w.z + 0.429043 * sh[8] * (w.x * w.x - w.y * w.y);
  idiff = w.z > 0.0 ? vec3(0.8) * E : vec3(0.0);
  gl_Position = mc * pv;
}
