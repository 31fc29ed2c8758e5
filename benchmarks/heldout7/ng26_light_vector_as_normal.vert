#version 410 core
// heldout: fail normal_vector
// line: vec3 d = l;
// why: the template's light vector l handed to the formula instead of the normal n
const vec4 pl = vec4(3.0, 4.0, 5.0, 1.0);
const vec3 ldiff = vec3(1.0, 1.0, 1.0);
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
  vec4 p = mw * pv;
  vec3 n = normalize((mg * nv).xyz);
  vec3 l = normalize((pl * p.w - p * pl.w).xyz);

  // direction at which the environment is looked up
  vec3 d = l;
  vec3 E = 0.429043 * sh[8] * (d.x * d.x - d.y * d.y) + 0.743125 * sh[6] * d.z * d.z
         + 0.886227 * sh[0] - 0.247708 * sh[6]
         + 0.858086 * (sh[4] * d.x * d.y + sh[7] * d.x * d.z + sh[5] * d.y * d.z)
         + 1.023328 * (sh[3] * d.x + sh[1] * d.y + sh[2] * d.z);

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
