// expect: term_mismatch @ vec3 irr = k4 * sh[0]
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
void main()
{
  vec3 nrm = normalize((mg * nv).xyz);
  vec3 irr = k4 * sh[0]
           + 2.0 * k2 * (sh[3] * nrm.x + sh[1] * nrm.y + sh[2] * nrm.z)
           + 2.0 * k1 * (sh[4] * nrm.x * nrm.y + sh[5] * nrm.y * nrm.z + sh[7] * nrm.x * nrm.z)
           + k3 * sh[6] * nrm.z * nrm.z - k5 * sh[6];
  idiff = vec3(0.8) * irr;
  gl_Position = mc * pv;
}
