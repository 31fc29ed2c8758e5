// expect: term_mismatch @ acc += 0.858086 * (sh[5]
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
void main()
{
  vec3 d = normalize((mg * nv).xyz);
  vec3 acc = 0.886227 * sh[0];
  acc += 1.023328 * (sh[1] * d.y + sh[2] * d.z + sh[3] * d.x);
  acc += 0.858086 * (sh[5] * d.y * d.z + sh[7] * d.x * d.z);
  acc += 0.743125 * sh[6] * d.z * d.z - 0.247708 * sh[6];
  acc += 0.429043 * sh[8] * (d.x * d.x - d.y * d.y);
  idiff = vec3(0.8) * acc;
  gl_Position = mc * pv;
}
