// expect: term_mismatch @ vec3 sum = vec3(0.0);
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float A[9] = float[9](0.886227, 1.023328, 1.023328, 1.023328, 0.858086, 0.858086, 0.743125, 0.858086, 0.429043);
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float Y[9] = float[9](1.0, n.y, n.z, n.x, n.x * n.y, n.y * n.z, n.z * n.z, n.x * n.z, n.x * n.x - n.y * n.y);
  vec3 sum = vec3(0.0);
  for (int k = 0; k < 9; ++k)
  {
    sum += A[k] * Y[k] * sh[k];
  }
  idiff = kdiff * sum;
  gl_Position = mc * pv;
}
