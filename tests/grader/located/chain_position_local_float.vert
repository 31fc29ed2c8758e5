// expect: normal_vector @ vec3 nrm = normalize(wpos.xyz / wpos.w);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
vec3 shade(vec3 n)
{
  float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
  vec3 e = k4 * sh[0] + 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z)
         + 2.0 * k1 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z)
         + k3 * sh[6] * n.z * n.z - k5 * sh[6] + k1 * sh[8] * (n.x * n.x - n.y * n.y);
  return kdiff * e;
}
void main(void)
{
  // ワールド座標の位置
  vec4 wpos = mw * pv;
  vec3 nrm = normalize(wpos.xyz / wpos.w);
  idiff = shade(nrm);
  gl_Position = mc * pv;
}
