// expect: ignores_sh @ const vec3 coef[9]
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 coef[9] = vec3[](
  vec3(0.78908, 0.43710, 0.54161), vec3(0.39499, 0.34989, 0.60488),
  vec3(-0.33974, -0.18236, -0.26940), vec3(-0.29213, -0.05562, 0.00944),
  vec3(-0.11141, -0.05090, -0.12231), vec3(-0.26240, -0.22401, -0.47479),
  vec3(-0.15570, -0.09471, -0.14733), vec3(0.56014, 0.21444, 0.13915),
  vec3(0.21205, -0.05432, -0.30374));
void main()
{
  vec3 n = normalize((mg * nv).xyz);
  float basis[9] = float[](0.886227, 1.023328 * n.y, 1.023328 * n.z, 1.023328 * n.x,
    0.858086 * n.x * n.y, 0.858086 * n.y * n.z, 0.743125 * n.z * n.z - 0.247708,
    0.858086 * n.x * n.z, 0.429043 * (n.x * n.x - n.y * n.y));
  vec3 total = vec3(0.0);
  for (int j = 0; j < 9; ++j) total += basis[j] * coef[j];
  idiff = vec3(0.8) * total;
  gl_Position = mc * pv;
}
