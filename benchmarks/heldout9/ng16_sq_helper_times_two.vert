#version 410 core
// heldout: fail term_mismatch
// line: return a * 2.0;
// why: a helper "sq" for squares returns a * 2.0 instead of a * a (x^2 - y^2 and z^2 both wrong)

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

float sq(float a)
{
  return a * 2.0;
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 e = 0.429043 * sh[8] * (sq(x) - sq(y)) + 0.743125 * sh[6] * sq(z) + 0.886227 * sh[0] - 0.247708 * sh[6]
         + 0.858086 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 1.023328 * (sh[3] * x + sh[1] * y + sh[2] * z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
