// expect: term_mismatch @ Band b = Band(0.429043, 0.511664, 0.886227, 0.743125, 0.247708);
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
struct Band
{
  float c1;
  float c2;
  float c3;
  float c4;
  float c5;
};
void main(void)
{
  Band b = Band(0.429043, 0.511664, 0.886227, 0.743125, 0.247708);
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = b.c4 * sh[0];
  e += 2.0 * b.c2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  e += 2.0 * b.c1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);
  e += b.c1 * sh[8] * (n.x * n.x - n.y * n.y);
  e += b.c3 * sh[6] * n.z * n.z;
  e -= b.c5 * sh[6];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
