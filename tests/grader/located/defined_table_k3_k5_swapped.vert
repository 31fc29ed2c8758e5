// expect: term_mismatch @ float c[5] = float[5](0.429043, 0.511664, 0.247708, 0.886227, 0.743125);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  float c[5] = float[5](0.429043, 0.511664, 0.247708, 0.886227, 0.743125);
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = c[3] * sh[0] + 2.0 * c[1] * (sh[1] * n.y + sh[2] * n.z + sh[3] * n.x)
         + c[2] * sh[6] * n.z * n.z - c[4] * sh[6] + c[0] * sh[8] * (n.x * n.x - n.y * n.y)
         + 2.0 * c[0] * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z);
  idiff = vec3(0.8) * e;
  gl_Position = mc * pv;
}
