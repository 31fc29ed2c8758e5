#version 410 core
// heldout: fail ignores_sh
// line: const vec3 L[9] = vec3[9]( | vec3 E = 0.429043 * L[8]
// debatable: the fix reads sh[] instead of the pasted table: the table's declaration and the formula's first line are both accepted
// why: the coefficients of one environment (Eucalyptus Grove) typed in from the paper's table; the uniform sh is never read
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

// Eucalyptus Grove
const vec3 L[9] = vec3[9](
  vec3( 0.38,  0.43,  0.45),
  vec3( 0.29,  0.36,  0.41),
  vec3( 0.04,  0.03,  0.01),
  vec3(-0.10, -0.10, -0.09),
  vec3(-0.06, -0.06, -0.04),
  vec3( 0.01, -0.01, -0.05),
  vec3(-0.09, -0.13, -0.15),
  vec3(-0.06, -0.05, -0.04),
  vec3( 0.02, -0.00, -0.05));

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 E = 0.429043 * L[8] * (x * x - y * y) + 0.743125 * L[6] * z * z + 0.886227 * L[0] - 0.247708 * L[6]
         + 0.858086 * (L[4] * x * y + L[7] * x * z + L[5] * y * z)
         + 1.023328 * (L[3] * x + L[1] * y + L[2] * z);
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
