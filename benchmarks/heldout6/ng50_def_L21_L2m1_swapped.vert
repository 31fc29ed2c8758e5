#version 410 core
// heldout: fail term_mismatch
// line: #define L2m1 sh[7] | #define L21  sh[5]
// why: L2-1 and L21 given each other's index
//
// ggsample10: everything as macros, the constants derived exactly
//

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

#define PI      3.14159265
#define SQRT_PI sqrt(PI)
#define K1 (PI / 4.0 * 0.25 * sqrt(15.0 / PI))
#define K2 (PI / 3.0 * sqrt(3.0 / (4.0 * PI)))
#define K3 (PI / 4.0 * 0.75 * sqrt(5.0 / PI))
#define K4 (SQRT_PI / 2.0)
#define K5 (PI / 4.0 * 0.25 * sqrt(5.0 / PI))

#define L00  sh[0]
#define L1m1 sh[1]
#define L10  sh[2]
#define L11  sh[3]
#define L2m2 sh[4]
#define L2m1 sh[7]
#define L20  sh[6]
#define L21  sh[5]
#define L22  sh[8]

#define X n.x
#define Y n.y
#define Z n.z

#define BAND0 (K4 * L00 - K5 * L20)
#define BAND1 (2.0 * K2 * (L11 * X + L1m1 * Y + L10 * Z))
#define BAND2 (K1 * L22 * (X * X - Y * Y) + K3 * L20 * Z * Z + 2.0 * K1 * (L2m2 * X * Y + L21 * X * Z + L2m1 * Y * Z))
#define IRRADIANCE (BAND0 + BAND1 + BAND2)

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  idiff = kdiff * IRRADIANCE;
  gl_Position = mc * pv;
}
