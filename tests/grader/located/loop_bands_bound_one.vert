// expect: term_mismatch @ for (int band = 0; band < 1; band++)
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
const float A[3] = float[3](3.14159265, 2.09439510, 0.78539816);

void main(void)
{
  vec3 d = normalize((mg * nv).xyz);
  float Y[9] = float[9](0.282095, 0.488603 * d.y, 0.488603 * d.z, 0.488603 * d.x,
                        1.092548 * d.x * d.y, 1.092548 * d.y * d.z, 0.315392 * (3.0 * d.z * d.z - 1.0),
                        1.092548 * d.x * d.z, 0.546274 * (d.x * d.x - d.y * d.y));
  vec3 e = vec3(0.0);
  for (int band = 0; band < 1; band++)
  {
    for (int m = -band; m <= band; m++)
    {
      int k = band * (band + 1) + m;
      e += A[band] * Y[k] * sh[k];
    }
  }
  e += A[2] * (Y[4] * sh[4] + Y[5] * sh[5] + Y[6] * sh[6] + Y[7] * sh[7] + Y[8] * sh[8]);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
