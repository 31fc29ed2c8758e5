// expect: pass
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

#define PI 3.14159265358979
#define K1 (PI / 4.0 * 0.25 * sqrt(15.0 / PI))
#define K2 (PI / 3.0 * sqrt(3.0 / (4.0 * PI)))
#define K3 (PI / 4.0 * 0.75 * sqrt(5.0 / PI))
#define K4 (sqrt(PI) / 2.0)
#define K5 (PI / 4.0 * 0.25 * sqrt(5.0 / PI))
#define KDIFF vec3(0.8)

void main()
{
  vec3 m = normalize((mg * nv).xyz);
  vec3 c = K4 * sh[0] + 2.0 * K2 * (sh[3] * m.x + sh[1] * m.y + sh[2] * m.z)
         + 2.0 * K1 * (sh[4] * m.x * m.y + sh[7] * m.x * m.z + sh[5] * m.y * m.z)
         + K3 * sh[6] * m.z * m.z - K5 * sh[6] + K1 * sh[8] * (m.x * m.x - m.y * m.y);
  idiff = KDIFF * c;
  gl_Position = mc * pv;
}
