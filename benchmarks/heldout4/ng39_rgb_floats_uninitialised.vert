#version 410 core
// heldout: fail uninitialized_read
// line: float r, g, b;
// why: three scalar sums declared without a value and accumulated with +=: their start value is undefined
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

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  float w[9] = float[9](k4,
                        2.0 * k2 * y, 2.0 * k2 * z, 2.0 * k2 * x,
                        2.0 * k1 * x * y, 2.0 * k1 * y * z, k3 * z * z - k5,
                        2.0 * k1 * x * z, k1 * (x * x - y * y));

  float r, g, b;
  for (int i = 0; i < 9; i++)
  {
    r += w[i] * sh[i].r;
    g += w[i] * sh[i].g;
    b += w[i] * sh[i].b;
  }

  idiff = kdiff * vec3(r, g, b);
  gl_Position = mc * pv;
}
