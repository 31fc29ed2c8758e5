#version 410 core
// heldout: fail normal_vector
// line: vec3 e = irradiance(v);
// debatable: the line that defines v is correct as a view vector; the mistake is passing it where the normal belongs
// why: the template's eye-space position kept, a view vector v = -p made beside the normal, and the irradiance evaluated at v instead of n.

// light (no longer used)
const vec4 pl = vec4(3.0, 4.0, 5.0, 1.0);

// material
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

vec3 irradiance(vec3 d)
{
  const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
  return k1 * sh[8] * (d.x * d.x - d.y * d.y) + k3 * sh[6] * d.z * d.z + k4 * sh[0] - k5 * sh[6]
       + 2.0 * k1 * (sh[4] * d.x * d.y + sh[7] * d.x * d.z + sh[5] * d.y * d.z)
       + 2.0 * k2 * (sh[3] * d.x + sh[1] * d.y + sh[2] * d.z);
}

void main(void)
{
  vec4 p = mw * pv;
  vec3 n = normalize((mg * nv).xyz);
  vec3 v = normalize(-p.xyz);
  vec3 e = irradiance(v);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
