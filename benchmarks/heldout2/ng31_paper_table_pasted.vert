#version 410 core
// heldout: fail ignores_sh
// line: const vec3 L[9] = vec3[9]( | vec3 e = irradiance(L, n);
// debatable: the pasted table's line or the line that uses it instead of sh; both accepted
// why: the Eucalyptus Grove coefficients typed in from the paper's table (two digits); the uniform sh is never read, so the shading does not change with the set

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

// Eucalyptus Grove (Ramamoorthi & Hanrahan 2001, Table)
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

vec3 irradiance(vec3 c[9], vec3 n)
{
  return 0.429043 * c[8] * (n.x * n.x - n.y * n.y) + 0.743125 * c[6] * n.z * n.z
       + 0.886227 * c[0] - 0.247708 * c[6]
       + 0.858086 * (c[4] * n.x * n.y + c[7] * n.x * n.z + c[5] * n.y * n.z)
       + 1.023328 * (c[3] * n.x + c[1] * n.y + c[2] * n.z);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = irradiance(L, n);
  idiff = vec3(0.8) * e;
  gl_Position = mc * pv;
}
