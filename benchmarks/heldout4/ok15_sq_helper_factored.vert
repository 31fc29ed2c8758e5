#version 410 core
// heldout: pass
// why: x^2 - y^2 written (x + y)(x - y), squares by a helper sq(), the linear terms factored by coefficient
//

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

float sq(float v)
{
  return v * v;
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;

  vec3 e = k1 * sh[8] * ((x + y) * (x - y));
  e += sh[6] * (k3 * sq(z) - k5);
  e += k4 * sh[0];
  e += 2.0 * k1 * (x * (sh[4] * y + sh[7] * z) + sh[5] * y * z);
  e += 2.0 * k2 * (x * sh[3] + y * sh[1] + z * sh[2]);

  idiff = kdiff * e;
  gl_Position = mc * pv;
}
