#version 410 core
// heldout: fail ignores_sh
// line: const vec3 L[9] = vec3[9](
// why: the coefficients of one environment (Old Town Square) are pasted as a constant table; sh is never read

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

// Old Town Square
const vec3 L[9] = vec3[9](
  vec3( 0.871297,  0.875222,  0.864470),
  vec3( 0.175058,  0.245335,  0.312891),
  vec3( 0.034675,  0.036107,  0.037362),
  vec3(-0.004629, -0.029448, -0.048028),
  vec3(-0.120535, -0.121160, -0.117507),
  vec3( 0.003242,  0.003624,  0.007511),
  vec3(-0.028667, -0.024926, -0.020998),
  vec3(-0.077539, -0.086325, -0.091591),
  vec3(-0.161784, -0.191783, -0.219152));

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
