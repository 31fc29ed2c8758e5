#version 150 core
#extension GL_ARB_explicit_attrib_location : enable
// heldout: pass
// why: the older template's header and `uniform vec3 sh[9]`, factored by axis
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[9];

out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;

  vec3 ex = x * (k1 * sh[8] * x + 2.0 * k1 * (sh[4] * y + sh[7] * z) + 2.0 * k2 * sh[3]);
  vec3 ey = y * (-k1 * sh[8] * y + 2.0 * k1 * sh[5] * z + 2.0 * k2 * sh[1]);
  vec3 ez = z * (k3 * sh[6] * z + 2.0 * k2 * sh[2]);
  vec3 e0 = k4 * sh[0] - k5 * sh[6];

  idiff = kdiff * (ex + ey + ez + e0);
  gl_Position = mc * pv;
}
