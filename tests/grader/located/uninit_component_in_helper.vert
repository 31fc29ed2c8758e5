// expect: uninitialized_read @ float cy;
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float K[5] = float[5](0.429043, 0.511664, 0.743125, 0.886227, 0.247708);
vec3 shade(vec3 d)
{
  float cx = d.x;
  float cy;
  float cz = d.z;
  return K[3] * sh[0] - K[4] * sh[6] + K[2] * sh[6] * cz * cz
       + 2.0 * K[1] * (sh[1] * cy + sh[2] * cz + sh[3] * cx)
       + 2.0 * K[0] * (sh[4] * cx * cy + sh[5] * cy * cz + sh[7] * cx * cz)
       + K[0] * sh[8] * (cx * cx - cy * cy);
}
void main(void)
{
  idiff = kdiff * shade(normalize((mg * nv).xyz));
  gl_Position = mc * pv;
}
