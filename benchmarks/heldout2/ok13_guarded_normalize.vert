#version 410 core
// heldout: pass
// why: the normalisation guarded against a zero normal with ?: (never taken on a mesh); constants as global non-const floats

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

float k1 = 0.429043;
float k2 = 0.511664;
float k3 = 0.743125;
float k4 = 0.886227;
float k5 = 0.247708;

void main(void)
{
  vec3 m = (mg * nv).xyz;
  float len = length(m);
  vec3 n = len > 0.0 ? m / len : vec3(0.0, 0.0, 1.0);

  vec3 e = k1 * sh[8] * (n.x * n.x - n.y * n.y) + k3 * sh[6] * n.z * n.z + k4 * sh[0] - k5 * sh[6]
         + 2.0 * k1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
         + 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);

  idiff = vec3(0.8) * e;
  gl_Position = mc * pv;
}
