#version 410 core
// heldout: fail loop_limit
// line: for (int l = 2; l >= 0; l++)
// why: meant to count the bands down, but l++ never makes l negative: the loop does not end
//
// ggsample10: 球面調和関数による放射照度 (バンドごとのループ)
// sh[l * l + l + m] が L_lm
//

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

// k1, k2, k3, k4, k5 の順
const float k[5] = float[5](0.429043, 0.511664, 0.743125, 0.886227, 0.247708);

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;

  // sh[] と同じ順の基底多項式: L00, L1-1, L10, L11, L2-2, L2-1, L20, L21, L22
  float p[9] = float[9](1.0, y, z, x, x * y, y * z, z * z, x * z, x * x - y * y);
  // 重み: 0 次 k4, 1 次 2 k2, 2 次 2 k1 (L20 は k3, L22 は k1)
  float w[9] = float[9](k[3], 2.0 * k[1], 2.0 * k[1], 2.0 * k[1], 2.0 * k[0], 2.0 * k[0], k[2], 2.0 * k[0], k[0]);

  // バンドごとの和
  vec3 band[3] = vec3[3](vec3(0.0), vec3(0.0), vec3(0.0));
  for (int l = 2; l >= 0; l++)
  {
    for (int m = -l; m <= l; m++)
    {
      int i = l * l + l + m;
      band[l] += w[i] * p[i] * sh[i];
    }
  }
  vec3 e = band[0] + band[1] + band[2] - k[4] * sh[6];
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
