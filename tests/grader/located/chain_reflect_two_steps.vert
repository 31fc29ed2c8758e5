// expect: normal_vector @ vec3 n = normalize(reflect(v, g));
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
void main(void)
{
  vec4 p = mw * pv;
  vec3 v = normalize(p.xyz / p.w);
  vec3 g = normalize((mg * nv).xyz);
  vec3 n = normalize(reflect(v, g));
  float x = n.x, y = n.y, z = n.z;
  vec3 e = k4 * sh[0] + 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z)
         + 2.0 * k1 * (sh[4] * x * y + sh[5] * y * z + sh[7] * x * z)
         + k3 * sh[6] * z * z - k5 * sh[6] + k1 * sh[8] * (x * x - y * y);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
