#version 410 core
// heldout: pass
// why: weight and basis arrays summed in a loop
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

  float basis[9] = float[9](
    1.0,               // L00
    y,                 // L1-1
    z,                 // L10
    x,                 // L11
    x * y,             // L2-2
    y * z,             // L2-1
    z * z,             // L20 (the -k5 part is added below)
    x * z,             // L21
    x * x - y * y      // L22
  );
  float weight[9] = float[9](
    0.886227,
    2.0 * 0.511664, 2.0 * 0.511664, 2.0 * 0.511664,
    2.0 * 0.429043, 2.0 * 0.429043, 0.743125, 2.0 * 0.429043, 0.429043
  );

  vec3 e = vec3(0.0);
  for (int i = 0; i < 9; ++i)
  {
    e += weight[i] * basis[i] * sh[i];
  }
  e -= 0.247708 * sh[6];

  idiff = kdiff * e;
  gl_Position = mc * pv;
}
