#version 410 core
// heldout: fail term_mismatch
// line: #define Y00 (1.0 / 2.0 * sqrt(PI))
// why: Y00 = 1 / (2 sqrt(pi)) written 1.0 / 2.0 * sqrt(PI), which is sqrt(pi) / 2 (L00 term pi times too big)
#define PI 3.14159265358979
#define Y00 (1.0 / 2.0 * sqrt(PI))
#define Y1 sqrt(3.0 / (4.0 * PI))
#define Y2 (0.5 * sqrt(15.0 / PI))
#define Y20 (0.25 * sqrt(5.0 / PI))
#define Y22 (0.25 * sqrt(15.0 / PI))

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 E = PI * Y00 * sh[0]
         + (2.0 * PI / 3.0) * Y1 * (sh[1] * n.y + sh[2] * n.z + sh[3] * n.x)
         + (PI / 4.0) * (Y2 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z)
                        + Y20 * sh[6] * (3.0 * n.z * n.z - 1.0)
                        + Y22 * sh[8] * (n.x * n.x - n.y * n.y));
  idiff = kdiff * E;
  gl_Position = mc * pv;
}
