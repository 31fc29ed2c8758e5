// expect: pass
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8);
const float c1 = 0.429043;
const float c2 = 0.511664;
const float c3 = 0.743125;
const float c4 = 0.886227;
const float c5 = 0.247708;

vec3 irradiance(vec3 n)
{
  mat3 wt = mat3(c4, 2.0 * c2, 2.0 * c2,
                 2.0 * c2, 2.0 * c1, 2.0 * c1,
                 c3, 2.0 * c1, c1);
  float b[9] = float[9](1.0, n.y, n.z, n.x, n.x * n.y, n.y * n.z,
                        n.z * n.z, n.x * n.z, n.x * n.x - n.y * n.y);
  vec3 e = -c5 * sh[6];
  for (int i = 0; i < 9; i++)
    e += wt[i / 3][i % 3] * b[i] * sh[i];
  return e;
}

void main(void)
{
  idiff = kdiff * irradiance(normalize((mg * nv).xyz));
  gl_Position = mc * pv;
}
