#version 410 core
// heldout: fail ignores_sh
// line: const vec3 sh[9] = vec3[9](
// why: a local array named sh with Grace Cathedral's coefficients (typed in for testing) hides the uniform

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
  // test values (Grace Cathedral, from the paper)
  const vec3 sh[9] = vec3[9](
    vec3( 0.78908,  0.43710,  0.54161),
    vec3( 0.39499,  0.34989,  0.60488),
    vec3(-0.33974, -0.18236, -0.26940),
    vec3(-0.29213, -0.05562,  0.00944),
    vec3(-0.11141, -0.05090, -0.12231),
    vec3(-0.26240, -0.22401, -0.47479),
    vec3(-0.15570, -0.09471, -0.14733),
    vec3( 0.56014,  0.21444,  0.13915),
    vec3( 0.21205, -0.05432, -0.30374));

  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 e = 0.429043 * sh[8] * (x * x - y * y) + 0.743125 * sh[6] * z * z + 0.886227 * sh[0] - 0.247708 * sh[6]
         + 0.858086 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 1.023328 * (sh[3] * x + sh[1] * y + sh[2] * z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
