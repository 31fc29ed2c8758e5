#version 410 core
// heldout: fail term_mismatch
// line: else if (i == 5) return z * z;
// why: the polynomial picked by an if chain whose z^2 case tests i == 5 again (it should be 6): index 6 falls through to the last case, x^2 - y^2
//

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

float poly(int i, float x, float y, float z)
{
  if (i == 0) return 1.0;
  else if (i == 1) return y;
  else if (i == 2) return z;
  else if (i == 3) return x;
  else if (i == 4) return x * y;
  else if (i == 5) return y * z;
  else if (i == 5) return z * z;
  else if (i == 7) return x * z;
  else return x * x - y * y;
}

void main(void)
{
  const float weight[9] = float[9](k4, 2.0 * k2, 2.0 * k2, 2.0 * k2, 2.0 * k1, 2.0 * k1, k3, 2.0 * k1, k1);
  vec3 n = normalize((mg * nv).xyz);

  vec3 E = -k5 * sh[6];
  for (int i = 0; i < 9; i++)
    E += weight[i] * poly(i, n.x, n.y, n.z) * sh[i];

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
