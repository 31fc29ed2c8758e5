// expect: link_error @ out vec3 i_diff;
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 i_diff;
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float w[9] = float[9](0.886227, 1.023328 * n.y, 1.023328 * n.z, 1.023328 * n.x,
                        0.858086 * n.x * n.y, 0.858086 * n.y * n.z, 0.743125 * n.z * n.z - 0.247708,
                        0.858086 * n.x * n.z, 0.429043 * (n.x * n.x - n.y * n.y));
  float r = 0.0, g = 0.0, b = 0.0;
  for (int i = 0; i < 9; i++)
  {
    r += w[i] * sh[i].r;
    g += w[i] * sh[i].g;
    b += w[i] * sh[i].b;
  }
  i_diff = kdiff * vec3(r, g, b);
  gl_Position = mc * pv;
}
