#version 410 core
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
  vec3 nrm = normalize((mg * nv).xyz);
  const float c_1 = 0.429043;
  const float k2 = 0.511664;
  const float c_3 = 0.743125;
  const float k4 = 0.886227;
  const float k5 = 0.247708;
  vec3 col = c_1 * sh[8] * (nrm.x * nrm.x - nrm.y * nrm.y)
                  + c_3 * sh[6] * nrm.z * nrm.z
                  + k4 * sh[0]
                  - k5 * sh[6]
                  + 2.0 * c_1 * (sh[4] * nrm.x * nrm.y + sh[7] * nrm.x * nrm.z + sh[5] * nrm.y * nrm.z)
                  + 2.0 * k2 * (sh[3] * nrm.x + sh[1] * nrm.y + sh[2] * nrm.z);
  idiff = kdiff * col;
  gl_Position = mc * pv;
}
