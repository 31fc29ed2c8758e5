// expect: channel_mismatch @ irr[0] += W[i] * Y[i] * sh[i][ch];
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float W[9] = float[9](0.886227, 1.023328, 1.023328, 1.023328, 0.858086, 0.858086, 0.743125, 0.858086, 0.429043);
void main(void)
{
  vec3 v = normalize((mg * nv).xyz);
  float Y[9] = float[9](1.0, v.y, v.z, v.x, v.x * v.y, v.y * v.z, v.z * v.z - 1.0 / 3.0, v.x * v.z, v.x * v.x - v.y * v.y);
  vec3 irr = vec3(0.0);
  for (int ch = 0; ch <= 2; ++ch)
  {
    for (int i = 0; i < 9; ++i)
      irr[0] += W[i] * Y[i] * sh[i][ch];
  }
  idiff = kdiff * irr;
  gl_Position = mc * pv;
}
