// expect: term_mismatch @ x * z, z * z, x * x - y * y
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
const float K[9] = float[9](0.886227, 1.023328, 1.023328, 1.023328, 0.858086, 0.858086, 0.743125, 0.858086, 0.429043);
vec3 irr(vec3 n)
{
  float x = n.x, y = n.y, z = n.z;
  float b[9] = float[9](1.0, y, z, x, x * y, y * z,
                        x * z, z * z, x * x - y * y);
  vec3 r = -0.247708 * sh[6];
  for (int k = 0; k < 9; k++) r += K[k] * b[k] * sh[k];
  return r;
}
void main(void)
{
  idiff = kdiff * irr(normalize((mg * nv).xyz));
  gl_Position = mc * pv;
}
