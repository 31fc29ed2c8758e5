#version 410 core
// heldout: fail extra_term
// line: idiff = lambert + kdiff * E;
// why: the point light's Lambert term kept and the environment added to it
//
// 点光源の拡散反射 + 環境光
//
const vec4 pl = vec4(3.0, 4.0, 5.0, 1.0);
const vec3 ldiff = vec3(1.0, 1.0, 1.0);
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
  vec4 p = mw * pv;
  vec3 n = normalize((mg * nv).xyz);
  vec3 l = normalize((pl * p.w - p * pl.w).xyz);
  vec3 lambert = max(dot(n, l), 0.0) * kdiff * ldiff;

  // 環境光（球面調和関数）
  const float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;
  vec3 E = c1 * sh[8] * (n.x * n.x - n.y * n.y) + c3 * sh[6] * n.z * n.z + c4 * sh[0] - c5 * sh[6]
         + 2.0 * c1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
         + 2.0 * c2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);

  idiff = lambert + kdiff * E;
  gl_Position = mc * pv;
}
