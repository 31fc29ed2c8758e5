#version 410 core
// heldout: fail term_mismatch
// line: vec3 t1 = -2.0 * k2
// why: band 1 negated (sign copied from the k5 term)
// 球面調和関数による環境光の放射照度 (Ramamoorthi & Hanrahan 2001)
// 係数: sh[0] = L00, sh[1] = L1-1, sh[2] = L10, sh[3] = L11, sh[4] = L2-2,
//       sh[5] = L2-1, sh[6] = L20, sh[7] = L21, sh[8] = L22

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);

  // constant term
  vec3 t0 = k4 * sh[0];
  // 1次
  vec3 t1 = -2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  // band 2, products of two axes
  vec3 t2 = 2.0 * k1 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z);
  // band 2, z squared and the k5 correction
  vec3 t3 = k3 * sh[6] * n.z * n.z - k5 * sh[6];
  // band 2, x^2 - y^2
  vec3 t4 = k1 * sh[8] * (n.x * n.x - n.y * n.y);
  vec3 irr = t0 + t1 + t2 + t3 + t4;
  idiff = kdiff * irr;
  gl_Position = mc * pv;
}
