// expect: term_mismatch @ c2 * (sh[3] * d.x + sh[1] * d.y + sh[2] * d.z)
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
vec3 shade(vec3 d)
{
  float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;
  return kdiff * (c4 * sh[0]
                + c2 * (sh[3] * d.x + sh[1] * d.y + sh[2] * d.z)
                + c1 * sh[8] * (d.x * d.x - d.y * d.y) + c3 * sh[6] * d.z * d.z - c5 * sh[6]
                + 2.0 * c1 * (sh[4] * d.x * d.y + sh[7] * d.x * d.z + sh[5] * d.y * d.z));
}
void main(void)
{
  idiff = shade(normalize((mg * nv).xyz));
  gl_Position = mc * pv;
}
