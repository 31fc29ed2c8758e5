#version 410 core
// heldout: pass
// why: constants derived exactly from pi

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

const float PI = 3.14159265358979;
const vec3 kdiff = vec3(0.8);

void main(void)
{
  float k1 = (PI / 4.0) * 0.25 * sqrt(15.0 / PI);
  float k2 = (PI / 3.0) * sqrt(3.0 / (4.0 * PI));
  float k3 = (PI / 4.0) * 0.75 * sqrt(5.0 / PI);
  float k4 = sqrt(PI) / 2.0;
  float k5 = (PI / 4.0) * 0.25 * sqrt(5.0 / PI);
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = k4 * sh[0] - k5 * sh[6];
  e += 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  e += k1 * sh[8] * (n.x * n.x - n.y * n.y) + k3 * sh[6] * n.z * n.z;
  e += 2.0 * k1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
