#version 410 core
// heldout: fail compile_error
// line: + 2 k2 (sh[3] * x + sh[1] * y + sh[2] * z);
// why: the slide's "2 k2 (...)" typed as written, without the multiplication signs

const vec3 kdiff = vec3(0.8, 0.8, 0.8);
const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 e = k1 * sh[8] * (x * x - y * y) + k3 * sh[6] * z * z + k4 * sh[0] - k5 * sh[6]
         + 2.0 * k1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 2 k2 (sh[3] * x + sh[1] * y + sh[2] * z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
