// expect: term_mismatch @ return base(d) - linear(d) + quad(d);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
vec3 base(vec3 d) { return k4 * sh[0] - k5 * sh[6]; }
vec3 linear(vec3 d) { return 2.0 * k2 * (sh[3] * d.x + sh[1] * d.y + sh[2] * d.z); }
vec3 quad(vec3 d)
{
  return k1 * sh[8] * (d.x * d.x - d.y * d.y) + k3 * sh[6] * d.z * d.z
       + 2.0 * k1 * (sh[4] * d.x * d.y + sh[5] * d.y * d.z + sh[7] * d.x * d.z);
}
vec3 total(vec3 d)
{
  return base(d) - linear(d) + quad(d);
}
void main(void)
{
  idiff = kdiff * total(normalize((mg * nv).xyz));
  gl_Position = mc * pv;
}
