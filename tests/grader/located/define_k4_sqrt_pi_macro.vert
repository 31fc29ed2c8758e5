// expect: term_mismatch @ #define K4 sqrt(PI)
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

#define PI 3.14159265358979
#define K1 (PI / 4.0 * 0.25 * sqrt(15.0 / PI))
#define K2 (PI / 3.0 * sqrt(3.0 / (4.0 * PI)))
#define K3 (PI / 4.0 * 0.75 * sqrt(5.0 / PI))
#define K4 sqrt(PI)
#define K5 (PI / 4.0 * 0.25 * sqrt(5.0 / PI))

void main()
{
  vec3 nrm = normalize((mg * nv).xyz);
  float x = nrm.x;
  float y = nrm.y;
  float z = nrm.z;
  vec3 c = K4 * sh[0];
  c += 2.0 * K2 * (sh[3] * x + sh[1] * y + sh[2] * z);
  c += 2.0 * K1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z);
  c += K3 * sh[6] * z * z - K5 * sh[6] + K1 * sh[8] * (x * x - y * y);
  idiff = vec3(0.8, 0.8, 0.8) * c;
  gl_Position = mc * pv;
}
