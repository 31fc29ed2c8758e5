// expect: pass
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
struct Weights { float k1; float k2; float k3; float k4; float k5; };
const Weights W = Weights(0.429043, 0.511664, 0.743125, 0.886227, 0.247708);
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = W.k1 * sh[8] * (n.x * n.x - n.y * n.y) + W.k3 * sh[6] * n.z * n.z + W.k4 * sh[0] - W.k5 * sh[6];
  e += 2.0 * W.k1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);
  e += 2.0 * W.k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
