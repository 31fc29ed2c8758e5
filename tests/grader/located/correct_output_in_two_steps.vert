// expect: pass
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float K[5] = float[5](0.429043, 0.511664, 0.743125, 0.886227, 0.247708);

void main(void)
{
  vec3 d = normalize((mg * nv).xyz);
  idiff = kdiff;
  idiff *= K[3] * sh[0] - K[4] * sh[6] + K[2] * sh[6] * d.z * d.z
         + 2.0 * K[1] * (sh[3] * d.x + sh[1] * d.y + sh[2] * d.z)
         + 2.0 * K[0] * (sh[4] * d.x * d.y + sh[5] * d.y * d.z + sh[7] * d.x * d.z)
         + K[0] * sh[8] * (d.x * d.x - d.y * d.y);
  gl_Position = mc * pv;
}
