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
void main(void)
{
  const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
  vec3 nn = normalize((mg * nv).xyz);
  vec3 acc = vec3(0.0);
  acc += k4 * sh[0];
  acc += 2.0 * k2 * sh[1] * nn.y;
  acc += 2.0 * k2 * sh[2] * nn.z;
  acc += 2.0 * k2 * sh[3] * nn.x;
  acc += 2.0 * k1 * sh[4] * nn.x * nn.y;
  acc += 2.0 * k1 * sh[5] * nn.y * nn.z;
  acc += (k3 * nn.z * nn.z - k5) * sh[6];
  acc += 2.0 * k1 * sh[7] * nn.x * nn.z;
  acc += k1 * (nn.x * nn.x - nn.y * nn.y) * sh[8];
  gl_Position = mc * pv;
  idiff = acc * kdiff;
}
