#version 410 core
// heldout: fail link_error
// line: vec3 irradiance(vec4 n) | vec3 irradiance(vec3 n);
// debatable: Mesa names no line (unresolved reference at link); the body (signature to fix) and the prototype are both accepted
// why: the prototype says irradiance(vec3) and main calls it with a vec3, but the body was written for a vec4: nothing defines irradiance(vec3)

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

vec3 irradiance(vec3 n);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  idiff = kdiff * irradiance(n);
  gl_Position = mc * pv;
}

vec3 irradiance(vec4 n)
{
  float x = n.x, y = n.y, z = n.z;
  return 0.429043 * sh[8] * (x * x - y * y) + 0.743125 * sh[6] * z * z + 0.886227 * sh[0] - 0.247708 * sh[6]
       + 0.858086 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
       + 1.023328 * (sh[3] * x + sh[1] * y + sh[2] * z);
}
