// expect: extra_term @ vec3 t8 = sh[8] * k1 * nx * nx - ny * ny;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
void main()
{
  vec3 n = normalize((mg * nv).xyz);
  float nx = n.x;
  float ny = n.y;
  float nz = n.z;
  vec3 t8 = sh[8] * k1 * nx * nx - ny * ny;
  vec3 rest = k3 * sh[6] * nz * nz + k4 * sh[0] - k5 * sh[6]
            + 2.0 * k1 * (sh[4] * nx * ny + sh[7] * nx * nz + sh[5] * ny * nz)
            + 2.0 * k2 * (sh[3] * nx + sh[1] * ny + sh[2] * nz);
  idiff = vec3(0.8) * (t8 + rest);
  gl_Position = mc * pv;
}
