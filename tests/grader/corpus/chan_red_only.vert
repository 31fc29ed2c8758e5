#version 410 core

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

// irradiance of one colour channel (floats are easier)
float irradiance(vec3 n)
{
  float x = n.x, y = n.y, z = n.z;
  return 0.429043 * sh[8].r * (x * x - y * y)
       + 0.743125 * sh[6].r * z * z
       + 0.886227 * sh[0].r
       - 0.247708 * sh[6].r
       + 0.858086 * (sh[4].r * x * y + sh[7].r * x * z + sh[5].r * y * z)
       + 1.023328 * (sh[3].r * x + sh[1].r * y + sh[2].r * z);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  idiff = kdiff * irradiance(n);
  gl_Position = mc * pv;
}
