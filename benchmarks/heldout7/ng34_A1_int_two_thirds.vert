#version 410 core
// heldout: fail term_mismatch
// line: float A1 = 2 / 3 * PI;
// why: 2 / 3 is an integer division (0), so band 1's weight is 0 and the whole band disappears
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
  const float PI = 3.141592654;
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  // convolution weights of the clamped cosine
  float A0 = PI;
  float A1 = 2 / 3 * PI;
  float A2 = PI / 4.0;

  vec3 E = A0 * 0.282095 * sh[0]
         + A1 * 0.488603 * (sh[1] * y + sh[2] * z + sh[3] * x)
         + A2 * (1.092548 * (sh[4] * x * y + sh[5] * y * z + sh[7] * x * z)
                 + 0.315392 * sh[6] * (3.0 * z * z - 1.0)
                 + 0.546274 * sh[8] * (x * x - y * y));

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
