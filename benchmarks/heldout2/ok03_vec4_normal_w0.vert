#version 410 core
// heldout: pass
// why: the normal kept as a vec4 with w = 0 (so normalize of the vec4 is right), 2 * k1 with integer literals

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const vec3 kdiff = vec3(0.8);
const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

void main(void)
{
  // a direction: w = 0, then normalize the whole vec4
  vec4 N = normalize(mg * vec4(nv.xyz, 0.0));

  vec3 E = k4 * sh[0] - k5 * sh[6]
         + k1 * sh[8] * (N.x * N.x - N.y * N.y)
         + k3 * sh[6] * N.z * N.z
         + 2 * k1 * (sh[4] * N.x * N.y + sh[7] * N.x * N.z + sh[5] * N.y * N.z)
         + 2 * k2 * (sh[3] * N.x + sh[1] * N.y + sh[2] * N.z);

  gl_Position = mc * pv;
  idiff = kdiff * E;
}
