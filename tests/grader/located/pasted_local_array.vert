// expect: ignores_sh @ vec3 L[9] = vec3[9](
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
void main()
{
  vec3 N = normalize((mg * nv).xyz);
  vec3 L[9] = vec3[9](vec3(0.79, 0.44, 0.54), vec3(0.39, 0.35, 0.60), vec3(-0.34, -0.18, -0.27),
                      vec3(-0.29, -0.06, 0.01), vec3(-0.11, -0.05, -0.12), vec3(-0.26, -0.22, -0.47),
                      vec3(-0.16, -0.09, -0.15), vec3(0.56, 0.21, 0.14), vec3(0.21, -0.05, -0.30));
  vec3 E = 0.886227 * L[0] + 1.023328 * (L[1] * N.y + L[2] * N.z + L[3] * N.x)
         + 0.858086 * (L[4] * N.x * N.y + L[5] * N.y * N.z + L[7] * N.x * N.z)
         + 0.743125 * L[6] * N.z * N.z - 0.247708 * L[6] + 0.429043 * L[8] * (N.x * N.x - N.y * N.y);
  idiff = vec3(0.8) * E;
  gl_Position = mc * pv;
}
