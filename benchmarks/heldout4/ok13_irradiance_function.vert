#version 410 core
// heldout: pass
// why: the whole irradiance in a function of the normal with a single return, constants as #define
//

#define K1 0.429043
#define K2 0.511664
#define K3 0.743125
#define K4 0.886227
#define K5 0.247708

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

vec3 irradiance(in vec3 n)
{
  float x = n.x, y = n.y, z = n.z;
  return K1 * sh[8] * (x * x - y * y) + K3 * sh[6] * z * z + K4 * sh[0] - K5 * sh[6]
       + 2 * K1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
       + 2 * K2 * (sh[3] * x + sh[1] * y + sh[2] * z);
}

void main(void)
{
  gl_Position = mc * pv;
  idiff = kdiff * irradiance(normalize((mg * nv).xyz));
}
