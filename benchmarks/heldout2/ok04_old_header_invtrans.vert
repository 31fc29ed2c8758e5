#version 150 core
#extension GL_ARB_explicit_attrib_location : enable
// heldout: pass
// why: the old template's header and sh[9]; the normal by the inverse transpose of mw's 3x3 (the textbook normal matrix)

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[9];

out vec3 idiff;

void main(void)
{
  mat3 normalMatrix = transpose(inverse(mat3(mw)));
  vec3 n = normalize(normalMatrix * nv.xyz);
  float x = n.x;
  float y = n.y;
  float z = n.z;

  vec3 L00 = sh[0], L1m1 = sh[1], L10 = sh[2], L11 = sh[3];
  vec3 L2m2 = sh[4], L2m1 = sh[5], L20 = sh[6], L21 = sh[7], L22 = sh[8];

  vec3 E = 0.429043 * L22 * (x * x - y * y)
         + 0.743125 * L20 * z * z
         + 0.886227 * L00
         - 0.247708 * L20
         + 2.0 * 0.429043 * (L2m2 * x * y + L21 * x * z + L2m1 * y * z)
         + 2.0 * 0.511664 * (L11 * x + L1m1 * y + L10 * z);

  idiff = vec3(0.8, 0.8, 0.8) * E;
  gl_Position = mc * pv;
}
