#version 410 core
// heldout: fail extra_term
// line: vec3 irr = vec3(0.05);
// why: the sum is started at a small grey "so nothing is black": a constant added

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);

  vec3 irr = vec3(0.05);
  irr += k4 * sh[0];
  irr += 2.0 * k2 * sh[1] * n.y;
  irr += 2.0 * k2 * sh[2] * n.z;
  irr += 2.0 * k2 * sh[3] * n.x;
  irr += 2.0 * k1 * sh[4] * n.x * n.y;
  irr += 2.0 * k1 * sh[5] * n.y * n.z;
  irr += k3 * sh[6] * n.z * n.z - k5 * sh[6];
  irr += 2.0 * k1 * sh[7] * n.x * n.z;
  irr += k1 * sh[8] * (n.x * n.x - n.y * n.y);

  idiff = kdiff * irr;
  gl_Position = mc * pv;
}
