#version 410 core
// heldout: pass
// why: sh copied into a local array, a float helper for squares, 2 * k with integer literals, gl_Position written first, the normal by mat3(mg)

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

float sq(float v) { return v * v; }

void main(void)
{
  gl_Position = mc * pv;

  vec3 L[9] = vec3[9](sh[0], sh[1], sh[2], sh[3], sh[4], sh[5], sh[6], sh[7], sh[8]);
  vec3 N = normalize(mat3(mg) * vec3(nv));

  const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
  vec3 irradiance = k1 * L[8] * (sq(N.x) - sq(N.y))
                  + k3 * L[6] * sq(N.z)
                  + k4 * L[0]
                  - k5 * L[6]
                  + 2 * k1 * (L[4] * N.x * N.y + L[7] * N.x * N.z + L[5] * N.y * N.z)
                  + 2 * k2 * (L[3] * N.x + L[1] * N.y + L[2] * N.z);

  idiff = vec3(0.8, 0.8, 0.8) * irradiance;
}
