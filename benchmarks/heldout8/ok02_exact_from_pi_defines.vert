#version 410 core
// heldout: pass
// why: constants derived exactly with #define chains

#define PI 3.14159265358979
#define A0 PI
#define A1 (2.0 * PI / 3.0)
#define A2 (PI / 4.0)
#define Y00  (0.5 * sqrt(1.0 / PI))
#define Y1   sqrt(3.0 / (4.0 * PI))
#define Y2X  (0.5 * sqrt(15.0 / PI))
#define Y20  (0.25 * sqrt(5.0 / PI))
#define Y22  (0.25 * sqrt(15.0 / PI))

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw, mc, mg;
uniform vec3 sh[10];
out vec3 idiff;

const vec3 kdiff = vec3(0.8);

void main()
{
  vec3 N = normalize((mg * nv).xyz);
  float X = N.x, Y = N.y, Z = N.z;

  vec3 E = A0 * Y00 * sh[0]
         + A1 * Y1 * (sh[1] * Y + sh[2] * Z + sh[3] * X)
         + A2 * Y2X * (sh[4] * X * Y + sh[5] * Y * Z + sh[7] * X * Z)
         + A2 * Y20 * sh[6] * (3.0 * Z * Z - 1.0)
         + A2 * Y22 * sh[8] * (X * X - Y * Y);

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
