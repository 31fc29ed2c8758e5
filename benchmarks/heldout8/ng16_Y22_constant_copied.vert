#version 410 core
// heldout: fail term_mismatch
// line: float y22 = 1.092548 * (n.x * n.x - n.y * n.y);
// why: Y22's constant is 0.546274; the cross terms' 1.092548 was copied onto it (L22 twice too large)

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

  // Y_lm(n)
  float y00  = 0.282095;
  float y1m1 = 0.488603 * n.y;
  float y10  = 0.488603 * n.z;
  float y11  = 0.488603 * n.x;
  float y2m2 = 1.092548 * n.x * n.y;
  float y2m1 = 1.092548 * n.y * n.z;
  float y20  = 0.315392 * (3.0 * n.z * n.z - 1.0);
  float y21  = 1.092548 * n.x * n.z;
  float y22 = 1.092548 * (n.x * n.x - n.y * n.y);

  // A0 = pi, A1 = 2pi/3, A2 = pi/4
  vec3 E = 3.141593 * y00 * sh[0]
         + 2.094395 * (y1m1 * sh[1] + y10 * sh[2] + y11 * sh[3])
         + 0.785398 * (y2m2 * sh[4] + y2m1 * sh[5] + y20 * sh[6] + y21 * sh[7] + y22 * sh[8]);

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
