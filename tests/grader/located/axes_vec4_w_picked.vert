// expect: normal_vector @ vec3 nrm = normalize(vec3(t.x, t.y, t.w));
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main()
{
  vec4 t = mg * nv;
  vec3 nrm = normalize(vec3(t.x, t.y, t.w));
  float x = nrm.x, y = nrm.y, z = nrm.z;
  vec3 irr = 0.429043 * sh[8] * (x * x - y * y) + 0.743125 * sh[6] * z * z + 0.886227 * sh[0]
           - 0.247708 * sh[6] + 0.858086 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
           + 1.023328 * (sh[3] * x + sh[1] * y + sh[2] * z);
  idiff = vec3(0.8) * irr;
  gl_Position = mc * pv;
}
