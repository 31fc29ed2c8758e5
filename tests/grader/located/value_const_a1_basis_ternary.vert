// expect: term_mismatch @ const float A1 = 2 / 3 * PI;
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const float PI = 3.141592653589793;
const float A0 = PI;
const float A1 = 2 / 3 * PI;
const float A2 = PI / 4.0;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float basis[9];
  basis[0] = 0.282095;
  basis[1] = 0.488603 * n.y;
  basis[2] = 0.488603 * n.z;
  basis[3] = 0.488603 * n.x;
  basis[4] = 1.092548 * n.x * n.y;
  basis[5] = 1.092548 * n.y * n.z;
  basis[6] = 0.315392 * (3.0 * n.z * n.z - 1.0);
  basis[7] = 1.092548 * n.x * n.z;
  basis[8] = 0.546274 * (n.x * n.x - n.y * n.y);
  vec3 e = vec3(0.0);
  for (int i = 0; i < 9; ++i)
  {
    float a = i == 0 ? A0 : (i < 4 ? A1 : A2); // 帯ごとの係数
    e += a * basis[i] * sh[i];
  }
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
