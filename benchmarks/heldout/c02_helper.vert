#version 410 core
// heldout: pass
// why: a helper function taking the normal and the array, int literal 2 * k1

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

float c1 = 0.429043;
float c2 = 0.511664;
float c3 = 0.743125;
float c4 = 0.886227;
float c5 = 0.247708;

vec3 irradiance(vec3 N, vec3 L[10])
{
  vec3 band0 = c4 * L[0] - c5 * L[6];
  vec3 band1 = 2 * c2 * (L[3] * N.x + L[1] * N.y + L[2] * N.z);
  vec3 band2 = c1 * L[8] * (N.x * N.x - N.y * N.y) + c3 * L[6] * N.z * N.z
             + 2 * c1 * (L[4] * N.x * N.y + L[7] * N.x * N.z + L[5] * N.y * N.z);
  return band0 + band1 + band2;
}

void main()
{
  vec3 normal = normalize((mg * nv).xyz);
  idiff = vec3(0.8) * irradiance(normal, sh);
  gl_Position = mc * pv;
}
