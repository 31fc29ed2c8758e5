#version 410 core
// heldout: fail term_mismatch
// line: vec3 L2m2 = sh[5];
// why: named coefficient locals; L2-2 read from sh[5] (L2-1's slot)

const vec3 kakusan = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  vec3 housen = normalize((mg * nv).xyz);
  float x = housen.x;
  float y = housen.y;
  float z = housen.z;

  vec3 L00 = sh[0];
  vec3 L1m1 = sh[1];
  vec3 L10 = sh[2];
  vec3 L11 = sh[3];
  vec3 L2m2 = sh[5];
  vec3 L2m1 = sh[5];
  vec3 L20 = sh[6];
  vec3 L21 = sh[7];
  vec3 L22 = sh[8];

  vec3 shoudo = 0.429043 * L22 * (x * x - y * y) + 0.743125 * L20 * z * z + 0.886227 * L00 - 0.247708 * L20
              + 2.0 * 0.429043 * (L2m2 * x * y + L21 * x * z + L2m1 * y * z)
              + 2.0 * 0.511664 * (L11 * x + L1m1 * y + L10 * z);
  idiff = kakusan * shoudo;
  gl_Position = mc * pv;
}
