// expect: term_mismatch @ const float K[5] = float[5](0.429043, 0.511664, 0.743125, 0.686227, 0.247708);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8);
const float K[5] = float[5](0.429043, 0.511664, 0.743125, 0.686227, 0.247708);

void main(void)
{
  vec3 N = normalize((mg * nv).xyz);
  vec3 ambient = K[3] * sh[0] - K[4] * sh[6];
  vec3 linear = 2.0 * K[1] * (sh[3] * N.x + sh[1] * N.y + sh[2] * N.z);
  vec3 quadratic = K[0] * sh[8] * (N.x * N.x - N.y * N.y) + K[2] * sh[6] * N.z * N.z
                 + 2.0 * K[0] * (sh[4] * N.x * N.y + sh[7] * N.x * N.z + sh[5] * N.y * N.z);
  idiff = kdiff * (ambient + linear + quadratic);
  gl_Position = mc * pv;
}
