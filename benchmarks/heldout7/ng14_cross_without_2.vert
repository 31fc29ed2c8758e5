#version 410 core
// heldout: fail term_mismatch
// line: vec3 cross = k1 * (L2m2 * x * y + L21 * x * z + L2m1 * y * z);
// why: the factor 2 on the band-2 cross terms left out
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
  float k1 = 0.429043;
  float k2 = 0.511664;
  float k3 = 0.743125;
  float k4 = 0.886227;
  float k5 = 0.247708;

  vec3 n = normalize((mg * nv).xyz);
  float x = n.x;
  float y = n.y;
  float z = n.z;

  vec3 L00 = sh[0];
  vec3 L1m1 = sh[1];
  vec3 L10 = sh[2];
  vec3 L11 = sh[3];
  vec3 L2m2 = sh[4];
  vec3 L2m1 = sh[5];
  vec3 L20 = sh[6];
  vec3 L21 = sh[7];
  vec3 L22 = sh[8];

  vec3 quad = k1 * L22 * (x * x - y * y) + k3 * L20 * z * z;
  vec3 cross = k1 * (L2m2 * x * y + L21 * x * z + L2m1 * y * z);
  vec3 lin = 2.0 * k2 * (L11 * x + L1m1 * y + L10 * z);
  vec3 dc = k4 * L00 - k5 * L20;

  idiff = kdiff * (quad + cross + lin + dc);
  gl_Position = mc * pv;
}
