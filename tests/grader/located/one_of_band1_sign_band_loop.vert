// expect: term_mismatch @ float s = (l == 1) ? -1.0 : 1.0;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float Y[9] = float[9](1.0, n.y, n.z, n.x, n.x * n.y, n.y * n.z, n.z * n.z, n.x * n.z, n.x * n.x - n.y * n.y);
  float A[3] = float[3](0.886227, 1.023328, 0.858086);
  vec3 e = vec3(0.0);
  for (int l = 0; l < 3; l++)
  {
    float s = (l == 1) ? -1.0 : 1.0;
    for (int m = -l; m <= l; m++)
    {
      int i = l * l + l + m;
      float w = (i == 6) ? 0.743125 : (i == 8 ? 0.429043 : A[l]);
      e += s * w * Y[i] * sh[i];
    }
  }
  idiff = kdiff * (e - 0.247708 * sh[6]);
  gl_Position = mc * pv;
}
