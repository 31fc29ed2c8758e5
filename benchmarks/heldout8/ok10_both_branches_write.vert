#version 410 core
// heldout: pass
// why: the output is written in both branches of an if on the hemisphere (same formula)

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  vec3 common_part = k4 * sh[0] - k5 * sh[6] + k3 * sh[6] * z * z
                   + k1 * sh[8] * (x * x - y * y)
                   + 2.0 * k1 * (sh[4] * x * y + sh[5] * y * z + sh[7] * x * z);

  // upper and lower hemisphere (I wanted to check the colours separately)
  if (z >= 0.0)
  {
    idiff = kdiff * (common_part + 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z));
  }
  else
  {
    idiff = kdiff * (common_part + 2.0 * k2 * (sh[3] * x + sh[1] * y) + 2.0 * k2 * sh[2] * z);
  }
  gl_Position = mc * pv;
}
