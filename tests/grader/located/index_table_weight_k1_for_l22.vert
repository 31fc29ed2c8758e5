// expect: term_mismatch @ const int PICK[9] = int[9](3, 1, 1, 1, 0, 0, 2, 0, 2);
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float KS[5] = float[5](0.429043, 0.511664, 0.743125, 0.886227, 0.247708);
const int PICK[9] = int[9](3, 1, 1, 1, 0, 0, 2, 0, 2);
const float TWO[9] = float[9](1.0, 2.0, 2.0, 2.0, 2.0, 2.0, 1.0, 2.0, 1.0);
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float Y[9] = float[9](1.0, n.y, n.z, n.x, n.x * n.y, n.y * n.z, n.z * n.z, n.x * n.z, n.x * n.x - n.y * n.y);
  vec3 e = -KS[4] * sh[6];
  for (int i = 0; i < 9; i++)
  {
    e += TWO[i] * KS[PICK[i]] * Y[i] * sh[i];
  }
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
