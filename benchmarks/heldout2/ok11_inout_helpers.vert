#version 410 core
// heldout: pass
// why: helpers that add into an inout accumulator, and the colour returned through an out parameter written on every path

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

void addConstant(inout vec3 acc)
{
  acc += 0.886227 * sh[0] - 0.247708 * sh[6];
}

void addLinear(inout vec3 acc, vec3 n)
{
  acc += 2.0 * 0.511664 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
}

void addQuadratic(inout vec3 acc, vec3 n)
{
  acc += 0.429043 * sh[8] * (n.x * n.x - n.y * n.y) + 0.743125 * sh[6] * n.z * n.z;
  acc += 2.0 * 0.429043 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);
}

void shade(in vec3 n, out vec3 colour)
{
  vec3 acc = vec3(0.0);
  addConstant(acc);
  addLinear(acc, n);
  addQuadratic(acc, n);
  colour = vec3(0.8, 0.8, 0.8) * acc;
}

void main(void)
{
  shade(normalize((mg * nv).xyz), idiff);
  gl_Position = mc * pv;
}
