// expect: term_mismatch @ Y[8] = 0.429043 * (n.x * n.x + n.y * n.y);
#version 410 core
const vec4 pl = vec4(3.0, 4.0, 5.0, 1.0);
const vec3 ldiff = vec3(1.0, 1.0, 1.0);
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float Y[9];
  Y[0] = 0.886227; Y[1] = 1.023328 * n.y; Y[2] = 1.023328 * n.z; Y[3] = 1.023328 * n.x;
  Y[4] = 0.858086 * n.x * n.y; Y[5] = 0.858086 * n.y * n.z; Y[6] = 0.743125 * n.z * n.z - 0.247708;
  Y[7] = 0.858086 * n.x * n.z;
  Y[8] = 0.429043 * (n.x * n.x + n.y * n.y);
  vec3 E = vec3(0.0);
  for (int i = 0; i < 9; i++)
    E += Y[i] * sh[i];
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
