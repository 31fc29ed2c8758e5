// expect: term_mismatch @ acc += W2[j] * P[j] * sh[4];
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

vec3 second_band(vec3 q)
{
  float W2[5] = float[5](0.858086, 0.858086, 0.743125, 0.858086, 0.429043);
  float P[5] = float[5](q.x * q.y, q.y * q.z, q.z * q.z, q.x * q.z, q.x * q.x - q.y * q.y);
  vec3 acc = -0.247708 * sh[6];
  for (int j = 0; j < 5; ++j)
  {
    acc += W2[j] * P[j] * sh[4];
  }
  return acc;
}

void main(void)
{
  vec3 q = normalize((mg * nv).xyz);
  vec3 e = 0.886227 * sh[0] + 1.023328 * (sh[1] * q.y + sh[2] * q.z + sh[3] * q.x);
  idiff = kdiff * (e + second_band(q));
  gl_Position = mc * pv;
}
