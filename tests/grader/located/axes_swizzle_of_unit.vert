// expect: normal_vector @ vec3 s = u.yxz;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

vec3 sh9(vec3 q)
{
  return 0.886227 * sh[0] - 0.247708 * sh[6]
       + 1.023328 * (sh[3] * q.x + sh[1] * q.y + sh[2] * q.z)
       + 0.858086 * (sh[4] * q.x * q.y + sh[5] * q.y * q.z + sh[7] * q.x * q.z)
       + 0.743125 * sh[6] * q.z * q.z + 0.429043 * sh[8] * (q.x * q.x - q.y * q.y);
}

void main(void)
{
  vec3 u = normalize(vec3(mg * nv));
  vec3 s = u.yxz;
  idiff = vec3(0.8) * sh9(s);
  gl_Position = mc * pv;
}
