#version 410 core
// heldout: fail extra_term
// line: vec3 e22 = k1 * sh[8] * x * x - y * y;
// why: brackets round x^2 - y^2 forgotten: -y^2 is added with no coefficient, and L22 loses its y^2 part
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
  float k1 = 0.429043;
  float k2 = 0.511664;
  float k3 = 0.743125;
  float k4 = 0.886227;
  float k5 = 0.247708;

  vec3 n = normalize((mg * nv).xyz);
  float x = n.x;
  float y = n.y;
  float z = n.z;

  vec3 e22 = k1 * sh[8] * x * x - y * y;
  vec3 e20 = k3 * sh[6] * z * z - k5 * sh[6];
  vec3 e00 = k4 * sh[0];
  vec3 e2c = 2.0 * k1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z);
  vec3 e1 = 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z);

  idiff = kdiff * (e22 + e20 + e00 + e2c + e1);
  gl_Position = mc * pv;
}
