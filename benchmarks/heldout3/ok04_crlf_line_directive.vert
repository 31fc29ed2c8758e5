#version 410 core
// heldout: pass
// why: CRLF line ends (saved on Windows) and a #line directive left over from a shader-include tool; the formula is the slide's, written term by term into named locals.
#line 4
//
// ggsample10.vert  SH irradiance
//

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
  const float k1 = 0.429043;
  const float k2 = 0.511664;
  const float k3 = 0.743125;
  const float k4 = 0.886227;
  const float k5 = 0.247708;

  vec3 n = normalize((mg * nv).xyz);
  float x = n.x;
  float y = n.y;
  float z = n.z;

  vec3 t22   = k1 * sh[8] * (x * x - y * y);
  vec3 t20   = k3 * sh[6] * z * z;
  vec3 t00   = k4 * sh[0];
  vec3 t20c  = k5 * sh[6];
  vec3 cross = 2.0 * k1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z);
  vec3 lin   = 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z);

  idiff = kdiff * (t22 + t20 + t00 - t20c + cross + lin);
  gl_Position = mc * pv;
}
