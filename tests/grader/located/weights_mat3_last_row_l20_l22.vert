// expect: term_mismatch @ k1,       2.0 * k1, k3);
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
void main()
{
  // the weight of sh[i] is G[i / 3][i % 3]
  mat3 G = mat3(k4,       2.0 * k2, 2.0 * k2,
                2.0 * k2, 2.0 * k1, 2.0 * k1,
                k1,       2.0 * k1, k3);
  vec3 n = normalize((mg * nv).xyz);
  mat3 P = mat3(1.0, n.y, n.z, n.x, n.x * n.y, n.y * n.z, n.z * n.z, n.x * n.z, n.x * n.x - n.y * n.y);
  vec3 e = -k5 * sh[6];
  for (int i = 0; i < 9; i++)
    e += G[i / 3][i % 3] * P[i / 3][i % 3] * sh[i];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
