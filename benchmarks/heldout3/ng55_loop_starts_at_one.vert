#version 410 core
// heldout: fail term_mismatch
// line: for (int i = 1; i < 9; ++i)
// why: the loop starts at 1 (the student's habit from a 1-based language), so the L00 term k4 L00 is never added.

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

struct Term
{
  float weight;
  float basis;
};

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  Term t[9];
  t[0] = Term(0.886227, 1.0);
  t[1] = Term(1.023328, n.y);
  t[2] = Term(1.023328, n.z);
  t[3] = Term(1.023328, n.x);
  t[4] = Term(0.858086, n.x * n.y);
  t[5] = Term(0.858086, n.y * n.z);
  t[6] = Term(0.743125, n.z * n.z);
  t[7] = Term(0.858086, n.x * n.z);
  t[8] = Term(0.429043, n.x * n.x - n.y * n.y);

  vec3 e = vec3(0.0);
  for (int i = 1; i < 9; ++i)
    e += t[i].weight * t[i].basis * sh[i];
  e -= 0.247708 * sh[6];

  idiff = kdiff * e;
  gl_Position = mc * pv;
}
