#version 410 core
// heldout: fail term_mismatch
// line: vec3 L2m1 = sh[7]; | vec3 L21  = sh[5];
// debatable: two assignments are wrong together; the fix edits both lines
// why: the student read sh[5] as L21 and sh[7] as L2-1 (m before its sign)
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
  vec3 L00  = sh[0];
  vec3 L1m1 = sh[1];
  vec3 L10  = sh[2];
  vec3 L11  = sh[3];
  vec3 L2m2 = sh[4];
  vec3 L2m1 = sh[7];
  vec3 L20  = sh[6];
  vec3 L21  = sh[5];
  vec3 L22  = sh[8];

  vec3 n = normalize((mg * nv).xyz);

  vec3 E = 0.429043 * L22 * (n.x * n.x - n.y * n.y)
         + 0.743125 * L20 * n.z * n.z
         + 0.886227 * L00
         - 0.247708 * L20
         + 2.0 * 0.429043 * (L2m2 * n.x * n.y + L21 * n.x * n.z + L2m1 * n.y * n.z)
         + 2.0 * 0.511664 * (L11 * n.x + L1m1 * n.y + L10 * n.z);

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
