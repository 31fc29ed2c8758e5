// expect: term_mismatch @ k1 * sh[7][ch], k3 * sh[6][ch], k2 * sh[2][ch],
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;

float quad(vec4 p, int ch)
{
  mat4 M = mat4(k1 * sh[8][ch], k1 * sh[4][ch], k1 * sh[7][ch], k2 * sh[3][ch],
                k1 * sh[4][ch], -k1 * sh[8][ch], k1 * sh[5][ch], k2 * sh[1][ch],
                k1 * sh[7][ch], k1 * sh[7][ch], k3 * sh[6][ch], k2 * sh[2][ch],
                k2 * sh[3][ch], k2 * sh[1][ch], k2 * sh[2][ch], k4 * sh[0][ch] - k5 * sh[6][ch]);
  return dot(p, M * p);
}

void main(void)
{
  vec4 p = vec4(normalize((mg * nv).xyz), 1.0);
  idiff = kdiff * vec3(quad(p, 0), quad(p, 1), quad(p, 2));
  gl_Position = mc * pv;
}
