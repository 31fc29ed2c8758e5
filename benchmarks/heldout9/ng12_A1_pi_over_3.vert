#version 410 core
// heldout: fail term_mismatch
// line: const float A1 = PI / 3.0;
// why: exact band weights; A1 = 2 pi / 3 written pi / 3 (band 1 halved)

const float PI = 3.141592653589793;
const float A0 = PI;
const float A1 = PI / 3.0;
const float A2 = PI / 4.0;

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  vec3 b0 = A0 * 0.5 * sqrt(1.0 / PI) * sh[0];
  vec3 b1 = A1 * sqrt(3.0 / (4.0 * PI)) * (sh[1] * y + sh[2] * z + sh[3] * x);
  vec3 b2 = A2 * (0.5 * sqrt(15.0 / PI) * (sh[4] * x * y + sh[5] * y * z + sh[7] * x * z)
                 + 0.25 * sqrt(5.0 / PI) * sh[6] * (3.0 * z * z - 1.0)
                 + 0.25 * sqrt(15.0 / PI) * sh[8] * (x * x - y * y));
  idiff = kdiff * (b0 + b1 + b2);
  gl_Position = mc * pv;
}
