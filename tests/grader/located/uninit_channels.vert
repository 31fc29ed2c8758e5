// expect: uninitialized_read @ float r, g, b;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
void main()
{
  vec3 n = normalize((mg * nv).xyz);
  float Y[9];
  Y[0] = 0.886227; Y[1] = 1.023328 * n.y; Y[2] = 1.023328 * n.z; Y[3] = 1.023328 * n.x;
  Y[4] = 0.858086 * n.x * n.y; Y[5] = 0.858086 * n.y * n.z; Y[6] = 0.743125 * n.z * n.z - 0.247708;
  Y[7] = 0.858086 * n.x * n.z; Y[8] = 0.429043 * (n.x * n.x - n.y * n.y);
  float r, g, b;
  for (int i = 0; i < 9; ++i)
  {
    r += Y[i] * sh[i].x;
    g += Y[i] * sh[i].y;
    b += Y[i] * sh[i].z;
  }
  idiff = vec3(0.8) * vec3(r, g, b);
  gl_Position = mc * pv;
}
