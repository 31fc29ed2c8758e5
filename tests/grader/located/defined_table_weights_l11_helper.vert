// expect: term_mismatch @ const float weight[9] = float[9](
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

const float weight[9] = float[9](0.886227, 1.023328, 1.023328, 0.858086, 0.858086, 0.858086, 0.743125, 0.858086, 0.429043);

vec3 irr(vec3 v)
{
  float basis[9] = float[9](1.0, v.y, v.z, v.x, v.x * v.y, v.y * v.z, v.z * v.z, v.x * v.z, v.x * v.x - v.y * v.y);
  vec3 sum = -0.247708 * sh[6];
  for (int j = 0; j < 9; j++)
    sum += weight[j] * basis[j] * sh[j];
  return sum;
}

void main(void)
{
  idiff = vec3(0.8) * irr(normalize((mg * nv).xyz));
  gl_Position = mc * pv;
}
