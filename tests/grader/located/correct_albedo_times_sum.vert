// expect: pass
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

const vec3 albedo = vec3(0.8);

void main(void)
{
  vec3 q = normalize((mg * nv).xyz);
  vec3 e = 0.886227 * sh[0] - 0.247708 * sh[6]
         + 1.023328 * (sh[1] * q.y + sh[2] * q.z + sh[3] * q.x)
         + 0.858086 * (sh[4] * q.x * q.y + sh[5] * q.y * q.z + sh[7] * q.x * q.z)
         + 0.743125 * sh[6] * q.z * q.z
         + 0.429043 * sh[8] * (q.x * q.x - q.y * q.y);
  idiff = e * albedo;
  gl_Position = mc * pv;
}
