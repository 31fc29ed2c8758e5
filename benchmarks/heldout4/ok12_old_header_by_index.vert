#version 150 core
#extension GL_ARB_explicit_attrib_location : enable
// heldout: pass
// why: the older template's header (150 core, sh[9]); the sum written coefficient by coefficient in sh[] order, each with its own weight
//

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[9];

out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x;
  float y = n.y;
  float z = n.z;

  vec3 e = sh[0] * 0.886227
         + sh[1] * (1.023328 * y)
         + sh[2] * (1.023328 * z)
         + sh[3] * (1.023328 * x)
         + sh[4] * (0.858086 * x * y)
         + sh[5] * (0.858086 * y * z)
         + sh[6] * (0.743125 * z * z - 0.247708)
         + sh[7] * (0.858086 * x * z)
         + sh[8] * (0.429043 * (x * x - y * y));

  idiff = kdiff * e;
  gl_Position = mc * pv;
}
