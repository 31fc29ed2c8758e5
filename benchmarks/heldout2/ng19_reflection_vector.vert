#version 410 core
// heldout: fail normal_vector
// line: vec3 r = reflect(v, n); | idiff = vec3(0.8) * irradiance(r);
// debatable: the line that makes the reflection vector or the line that uses it as the normal; both accepted
// why: the irradiance is looked up in the reflection direction (a specular idea) instead of the normal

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

vec3 irradiance(vec3 d)
{
  return k1 * sh[8] * (d.x * d.x - d.y * d.y) + k3 * sh[6] * d.z * d.z + k4 * sh[0] - k5 * sh[6]
       + 2.0 * k1 * (sh[4] * d.x * d.y + sh[7] * d.x * d.z + sh[5] * d.y * d.z)
       + 2.0 * k2 * (sh[3] * d.x + sh[1] * d.y + sh[2] * d.z);
}

void main(void)
{
  vec4 p = mw * pv;
  vec3 v = normalize(p.xyz);
  vec3 n = normalize((mg * nv).xyz);
  vec3 r = reflect(v, n);
  idiff = vec3(0.8) * irradiance(r);
  gl_Position = mc * pv;
}
