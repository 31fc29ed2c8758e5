// expect: term_mismatch @ irr += A[k] * Y[k] * sh[k + 1];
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
  vec3 d = normalize((mg * nv).xyz);
  float Y[9] = float[9](1.0, d.y, d.z, d.x, d.x * d.y, d.y * d.z, d.z * d.z, d.x * d.z, d.x * d.x - d.y * d.y);
  vec3 irr = vec3(0.0);
  for (int k = 0; k < 9; k++)
    irr += A[k] * Y[k] * sh[k + 1];
  irr -= 0.247708 * sh[6];
  idiff = kdiff * irr;
  gl_Position = mc * pv;
}
