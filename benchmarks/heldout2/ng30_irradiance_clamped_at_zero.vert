#version 410 core
// heldout: fail clamped
// line: vec3 E = max(irradiance(n), vec3(0.0));
// why: negative irradiance (it happens with 2nd-order SH) clamped to 0 before kdiff; the expected output is the plain sum

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

vec3 irradiance(vec3 n)
{
  const float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;
  return c1 * sh[8] * (n.x * n.x - n.y * n.y) + c3 * sh[6] * n.z * n.z + c4 * sh[0] - c5 * sh[6]
       + 2.0 * c1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
       + 2.0 * c2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 E = max(irradiance(n), vec3(0.0));
  idiff = vec3(0.8) * E;
  gl_Position = mc * pv;
}
