#version 410 core
// heldout: fail uninitialized_read
// line: vec3 q;
// debatable: where the driver happens to start q at 0 the numbers are right, and "Verdicts by meaning" then makes it a warning on a passing grade; a careful grader still rejects a sum started from an undefined value
// why: the quadratic band is accumulated with += into a local declared without a value, in a helper.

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

vec3 quadratic(vec3 n)
{
  vec3 q;
  q += k1 * sh[8] * (n.x * n.x - n.y * n.y);
  q += k3 * sh[6] * n.z * n.z;
  q += 2.0 * k1 * sh[4] * n.x * n.y;
  q += 2.0 * k1 * sh[7] * n.x * n.z;
  q += 2.0 * k1 * sh[5] * n.y * n.z;
  return q;
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = k4 * sh[0] - k5 * sh[6]
         + 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z)
         + quadratic(n);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
