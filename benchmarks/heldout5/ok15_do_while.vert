#version 410 core
// heldout: pass
// why: do-while over the nine coefficients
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
  int i = 0;
  do
  {
    e += w[i] * b[i] * sh[i];
    ++i;
  } while (i < 9);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
