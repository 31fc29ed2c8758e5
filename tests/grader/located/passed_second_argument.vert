// expect: normal_vector @ idiff = lit(kd, dirv);
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

vec3 lit(vec3 albedo, vec3 w)
{
  vec3 e = 0.886227 * sh[0] - 0.247708 * sh[6]
         + 1.023328 * (sh[3] * w.x + sh[1] * w.y + sh[2] * w.z)
         + 0.858086 * (sh[4] * w.x * w.y + sh[5] * w.y * w.z + sh[7] * w.x * w.z)
         + 0.743125 * sh[6] * w.z * w.z + 0.429043 * sh[8] * (w.x * w.x - w.y * w.y);
  return albedo * e;
}

void main(void)
{
  vec3 kd = vec3(0.8);
  vec4 wp = mw * pv;
  vec3 nn = normalize((mg * nv).xyz);
  vec3 dirv = normalize(wp.xyz);
  idiff = lit(kd, dirv);
  gl_Position = mc * pv;
}
