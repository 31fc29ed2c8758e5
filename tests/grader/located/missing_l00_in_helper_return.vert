// expect: term_mismatch @ return 2.0 * c2
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
#define C1 0.429043
#define C2 0.511664
#define C3 0.743125
#define C5 0.247708
vec3 shade(vec3 n)
{
  const float c1 = C1, c2 = C2, c3 = C3, c5 = C5;
  return 2.0 * c2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z)
       + 2.0 * c1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
       + c3 * sh[6] * n.z * n.z - c5 * sh[6] + c1 * sh[8] * (n.x * n.x - n.y * n.y);
}
void main()
{
  idiff = vec3(0.8) * shade(normalize((mg * nv).xyz));
  gl_Position = mc * pv;
}
