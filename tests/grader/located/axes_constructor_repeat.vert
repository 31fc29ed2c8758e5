// expect: normal_vector @ vec3 nn = vec3(g.x, g.x, g.z);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float A = 0.429043, B = 0.511664, C = 0.743125, D = 0.886227, F = 0.247708;

void main(void)
{
  vec3 g = normalize((mg * nv).xyz);
  vec3 nn = vec3(g.x, g.x, g.z);
  vec3 e = D * sh[0] - F * sh[6] + 2.0 * B * (sh[3] * nn.x + sh[1] * nn.y + sh[2] * nn.z)
         + 2.0 * A * (sh[4] * nn.x * nn.y + sh[5] * nn.y * nn.z + sh[7] * nn.x * nn.z)
         + C * sh[6] * nn.z * nn.z + A * sh[8] * (nn.x * nn.x - nn.y * nn.y);
  idiff = vec3(0.8) * e;
  gl_Position = mc * pv;
}
