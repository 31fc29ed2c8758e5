// expect: term_mismatch @ const float pi = 3.4;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8);
const float pi = 3.4;

void main(void)
{
  float a1 = 2.0 * pi / 3.0, a2 = pi / 4.0;
  float y1 = 0.5 * sqrt(3.0 / pi), y2a = 0.5 * sqrt(15.0 / pi), y2b = 0.25 * sqrt(5.0 / pi);
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = sqrt(pi) / 2.0 * sh[0]
         + a1 * y1 * (sh[1] * n.y + sh[2] * n.z + sh[3] * n.x)
         + a2 * y2a * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z)
         + a2 * y2b * sh[6] * (3.0 * n.z * n.z - 1.0)
         + a2 * 0.5 * y2a * sh[8] * (n.x * n.x - n.y * n.y);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
