// expect: term_mismatch @ float c2 = 0.611664;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
void main(void)
{
  float c1 = 0.429043;
  float c2 = 0.611664;
  float c3 = 0.743125;
  float c4 = 0.886227;
  float c5 = 0.247708;
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 band0 = c4 * sh[0];
  vec3 band1 = 2.0 * c2 * (sh[1] * y + sh[2] * z + sh[3] * x);
  vec3 band2 = 2.0 * c1 * (sh[4] * x * y + sh[5] * y * z + sh[7] * x * z)
             + c3 * sh[6] * z * z - c5 * sh[6] + c1 * sh[8] * (x * x - y * y);
  idiff = kdiff * (band0 + band1 + band2);
  gl_Position = mc * pv;
}
