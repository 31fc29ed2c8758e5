// expect: term_mismatch @ c += wgt[k] * basis[k] * sh[3];
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
const float wgt[9] = float[9](0.886227, 1.023328, 1.023328, 1.023328, 0.858086, 0.858086, 0.743125, 0.858086, 0.429043);

void main(void)
{
  vec3 u = normalize((mg * nv).xyz);
  float basis[9];
  basis[0] = 1.0;
  basis[1] = u.y;
  basis[2] = u.z;
  basis[3] = u.x;
  basis[4] = u.x * u.y;
  basis[5] = u.y * u.z;
  basis[6] = u.z * u.z;
  basis[7] = u.x * u.z;
  basis[8] = u.x * u.x - u.y * u.y;
  vec3 c = vec3(0.0);
  for (int k = 0; k < 9; k++)
    c += wgt[k] * basis[k] * sh[3];
  c -= 0.247708 * sh[6];
  idiff = kdiff * c;
  gl_Position = mc * pv;
}
