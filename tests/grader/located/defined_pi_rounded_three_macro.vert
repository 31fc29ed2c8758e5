// expect: term_mismatch @ #define M_PI 3.0
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

#define M_PI 3.0
#define C1 (M_PI / 4.0 * 0.25 * sqrt(15.0 / M_PI))
#define C2 (M_PI / 3.0 * sqrt(3.0 / (4.0 * M_PI)))
#define C3 (M_PI / 4.0 * 0.75 * sqrt(5.0 / M_PI))
#define C4 (sqrt(M_PI) / 2.0)
#define C5 (M_PI / 4.0 * 0.25 * sqrt(5.0 / M_PI))

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = C4 * sh[0] + 2.0 * C2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z)
         + C1 * sh[8] * (n.x * n.x - n.y * n.y) + C3 * sh[6] * n.z * n.z - C5 * sh[6]
         + 2.0 * C1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);
  idiff = vec3(0.8) * e;
  gl_Position = mc * pv;
}
