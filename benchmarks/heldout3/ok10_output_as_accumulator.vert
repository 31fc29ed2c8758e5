#version 410 core
// heldout: pass
// why: the output itself is the accumulator: zeroed, each term added with +=, the k5 term with -=, then scaled by kdiff with *= (reading an out variable is legal in a vertex shader).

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
  gl_Position = mc * pv;

  vec3 n = normalize((mg * nv).xyz);

  idiff  = vec3(0.0);
  idiff += 0.886227 * sh[0];
  idiff += 2.0 * 0.511664 * sh[1] * n.y;
  idiff += 2.0 * 0.511664 * sh[2] * n.z;
  idiff += 2.0 * 0.511664 * sh[3] * n.x;
  idiff += 2.0 * 0.429043 * sh[4] * n.x * n.y;
  idiff += 2.0 * 0.429043 * sh[5] * n.y * n.z;
  idiff += 0.743125 * sh[6] * n.z * n.z;
  idiff -= 0.247708 * sh[6];
  idiff += 2.0 * 0.429043 * sh[7] * n.x * n.z;
  idiff += 0.429043 * sh[8] * (n.x * n.x - n.y * n.y);
  idiff *= kdiff;
}
