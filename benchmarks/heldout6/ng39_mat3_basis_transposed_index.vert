#version 410 core
// heldout: fail term_mismatch
// line: B[i % 3][i / 3]
// why: the basis is read row-major while it was built column-major: coefficients meet the wrong polynomials
//
// ggsample10: the nine basis values precomputed in a mat3, their weights in another
//

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

// weight of sh[i] is W[i / 3][i % 3] (column-major, like the basis below)
const mat3 W = mat3(k4,       2.0 * k2, 2.0 * k2,
                    2.0 * k2, 2.0 * k1, 2.0 * k1,
                    k3,       2.0 * k1, k1);

void main()
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  mat3 B = mat3(1.0,   y,     z,
                x,     x * y, y * z,
                z * z, x * z, x * x - y * y);
  vec3 e = -k5 * sh[6];
  for (int i = 0; i < 9; ++i)
    e += W[i / 3][i % 3] * B[i % 3][i / 3] * sh[i];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
