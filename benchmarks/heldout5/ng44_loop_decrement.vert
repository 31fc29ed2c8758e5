#version 410 core
// heldout: fail loop_limit
// line: for (int i = 0; i < 9; i--)
// debatable: on llvmpipe the index also goes out of range
// why: i-- instead of i++: the loop never ends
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

const float w[9] = float[9](k4, 2.0 * k2, 2.0 * k2, 2.0 * k2, 2.0 * k1, 2.0 * k1, k3, 2.0 * k1, k1);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x;
  float y = n.y;
  float z = n.z;
  float b[9] = float[9](1.0, y, z, x, x * y, y * z, z * z, x * z, x * x - y * y);
  vec3 e = -k5 * sh[6];
  for (int i = 0; i < 9; i--)
  {
    e += w[i] * b[i] * sh[i];
  }
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
