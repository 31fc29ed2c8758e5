#version 410 core
// heldout: pass
// why: the polynomial factored by axis (x (..) + y (..) + z (..)), normal through mat3(mg)

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  vec3 n = normalize(mat3(mg) * nv.xyz);
  float x = n.x, y = n.y, z = n.z;
  const float a = 0.429043, b = 0.511664, c = 0.743125, d = 0.886227, f = 0.247708;

  vec3 e = d * sh[0] - f * sh[6]
         + x * (a * sh[8] * x + 2.0 * a * sh[4] * y + 2.0 * a * sh[7] * z + 2.0 * b * sh[3])
         + y * (-a * sh[8] * y + 2.0 * a * sh[5] * z + 2.0 * b * sh[1])
         + z * (c * sh[6] * z + 2.0 * b * sh[2]);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
