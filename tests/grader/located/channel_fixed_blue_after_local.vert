// expect: channel_mismatch @ light[2] = value;
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
#define K1 0.429043
#define K2 0.511664
#define K3 0.743125
#define K4 0.886227
#define K5 0.247708
void main(void)
{
  vec3 q = normalize((mg * nv).xyz);
  vec3 light = vec3(0.0);
  int c = 0;
  for (c = 0; c < 3; c += 1)
  {
    float value = K4 * sh[0][c] - K5 * sh[6][c] + K3 * sh[6][c] * q.z * q.z
                + 2.0 * K2 * (sh[1][c] * q.y + sh[2][c] * q.z + sh[3][c] * q.x)
                + 2.0 * K1 * (sh[4][c] * q.x * q.y + sh[5][c] * q.y * q.z + sh[7][c] * q.x * q.z)
                + K1 * sh[8][c] * (q.x * q.x - q.y * q.y);
    light[2] = value;
  }
  idiff = kdiff * light;
  gl_Position = mc * pv;
}
