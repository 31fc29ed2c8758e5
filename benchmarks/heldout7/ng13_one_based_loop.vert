#version 410 core
// heldout: fail term_mismatch
// line: e += w[k - 1] * Y[k - 1] * sh[k]; | for (int k = 1; k <= 9; k++)
// why: the loop counts k from 1 to 9 as on the slide and reads sh[k]; the array starts at sh[0], so every coefficient is one too far (and sh[9] is read)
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

  float Y[9] = float[](1.0, y, z, x, x * y, y * z, 3.0 * z * z - 1.0, x * z, x * x - y * y);
  float w[9] = float[](0.886227, 1.023328, 1.023328, 1.023328,
                       0.858086, 0.858086, 0.247708, 0.858086, 0.429043);

  vec3 e = vec3(0.0);
  for (int k = 1; k <= 9; k++)
  {
    e += w[k - 1] * Y[k - 1] * sh[k];
  }
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
