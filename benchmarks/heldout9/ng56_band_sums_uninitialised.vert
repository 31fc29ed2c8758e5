#version 410 core
// heldout: fail uninitialized_read
// line: vec3 band[3];
// why: per-band sums in an array never set to zero, accumulated in a loop over the coefficients

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

const int whichBand[9] = int[9](0, 1, 1, 1, 2, 2, 2, 2, 2);
const float A[3] = float[3](3.141593, 2.094395, 0.785398);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float Y[9] = float[9](0.282095, 0.488603 * n.y, 0.488603 * n.z, 0.488603 * n.x,
                        1.092548 * n.x * n.y, 1.092548 * n.y * n.z,
                        0.315392 * (3.0 * n.z * n.z - 1.0),
                        1.092548 * n.x * n.z, 0.546274 * (n.x * n.x - n.y * n.y));
  vec3 band[3];
  for (int i = 0; i < 9; i++)
    band[whichBand[i]] += Y[i] * sh[i];

  idiff = kdiff * (A[0] * band[0] + A[1] * band[1] + A[2] * band[2]);
  gl_Position = mc * pv;
}
