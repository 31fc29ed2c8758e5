#version 410 core
// heldout: pass
// why: CRLF line ends; the sum built step by step with += and -=, squares precomputed, an explicit scale of 1

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const vec3 kdiff = vec3(0.8, 0.8, 0.8);
const float scale = 1.0;  // no tone mapping needed

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float xx = n.x * n.x, yy = n.y * n.y, zz = n.z * n.z;
  float xy = n.x * n.y, yz = n.y * n.z, xz = n.x * n.z;

  vec3 E = 0.886227 * sh[0];
  E -= 0.247708 * sh[6];
  E += 0.743125 * sh[6] * zz;
  E += 0.429043 * sh[8] * (xx - yy);
  E += 0.858086 * sh[4] * xy;
  E += 0.858086 * sh[5] * yz;
  E += 0.858086 * sh[7] * xz;
  E += 1.023328 * sh[3] * n.x;
  E += 1.023328 * sh[1] * n.y;
  E += 1.023328 * sh[2] * n.z;

  idiff = scale * kdiff * E;
  gl_Position = mc * pv;
}
