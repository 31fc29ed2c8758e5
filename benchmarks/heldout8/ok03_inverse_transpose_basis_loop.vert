#version 410 core
// heldout: pass
// why: normal by transpose(inverse(mat3(mw))), basis and weight arrays summed in a loop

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
  mat3 normalMatrix = transpose(inverse(mat3(mw)));
  vec3 nn = normalize(normalMatrix * nv.xyz);

  float basis[9];
  basis[0] = 1.0;
  basis[1] = nn.y;
  basis[2] = nn.z;
  basis[3] = nn.x;
  basis[4] = nn.x * nn.y;
  basis[5] = nn.y * nn.z;
  basis[6] = nn.z * nn.z;
  basis[7] = nn.x * nn.z;
  basis[8] = nn.x * nn.x - nn.y * nn.y;

  float weight[9] = float[9](0.886227, 1.023328, 1.023328, 1.023328,
                             0.858086, 0.858086, 0.743125, 0.858086, 0.429043);

  vec3 irr = -0.247708 * sh[6];
  for (int i = 0; i < 9; i++)
  {
    irr += weight[i] * basis[i] * sh[i];
  }

  idiff = kdiff * irr;
  gl_Position = mc * pv;
}
