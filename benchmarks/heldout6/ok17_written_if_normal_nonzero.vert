#version 410 core
// heldout: pass
// debatable: a definite-assignment check that cannot see the condition is always true would call this output_not_written
// why: a correct answer: idiff written under if (length(n) > 0.0) with no else: no input can skip it, the normal is unit length
//
// ggsample10: SH irradiance, guarded against a degenerate normal
//

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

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

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  if (length(n) > 0.0)
  {
    vec3 e = k4 * sh[0] - k5 * sh[6]
           + 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z)
           + k1 * sh[8] * (n.x * n.x - n.y * n.y) + k3 * sh[6] * n.z * n.z
           + 2.0 * k1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);
    idiff = kdiff * e;
  }
  gl_Position = mc * pv;
}
