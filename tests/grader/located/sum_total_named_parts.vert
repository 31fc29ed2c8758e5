// expect: term_mismatch @ vec3 total = ambient + second;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float c1 = 0.429043;
const float c2 = 0.511664;
const float c3 = 0.743125;
const float c4 = 0.886227;
const float c5 = 0.247708;

void main(void)
{
  vec3 nrm = normalize(vec3(mg * nv));
  vec3 ambient = c4 * sh[0] - c5 * sh[6];
  vec3 first = 2.0 * c2 * (sh[3] * nrm.x + sh[1] * nrm.y + sh[2] * nrm.z);
  vec3 second = c1 * sh[8] * (nrm.x * nrm.x - nrm.y * nrm.y) + c3 * sh[6] * nrm.z * nrm.z
              + 2.0 * c1 * (sh[4] * nrm.x * nrm.y + sh[7] * nrm.x * nrm.z + sh[5] * nrm.y * nrm.z);
  vec3 total = ambient + second;
  idiff = vec3(0.8, 0.8, 0.8) * total;
  gl_Position = mc * pv;
}
