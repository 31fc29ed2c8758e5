#version 410 core
// heldout: fail term_mismatch
// line: const int   WHICH[9] = int[9](4, 1, 1, 1
// why: the slide's k4 looked up as K[4], which is k5 (the table is 0-based)
//
// ggsample10: constant tables say which k and which factor each coefficient takes
//

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float K[5]     = float[5](0.429043, 0.511664, 0.743125, 0.886227, 0.247708);  // k1 .. k5
const int   WHICH[9] = int[9](4, 1, 1, 1, 0, 0, 2, 0, 0);  // index into K for sh[i]
const int   TWICE[9] = int[9](1, 2, 2, 2, 2, 2, 1, 2, 1);  // the slide's factor 2

float poly(int i, float x, float y, float z)
{
  switch (i)
  {
    case 0: return 1.0;
    case 1: return y;
    case 2: return z;
    case 3: return x;
    case 4: return x * y;
    case 5: return y * z;
    case 6: return z * z;
    case 7: return x * z;
    default: return x * x - y * y;
  }
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = -K[4] * sh[6];
  for (int i = 0; i < 9; i++)
    e += float(TWICE[i]) * K[WHICH[i]] * poly(i, n.x, n.y, n.z) * sh[i];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
