#version 410 core
// heldout: pass
// why: one variable per basis function and per coefficient, the slide's formula term by term
//
// ggsample10 homework - SH irradiance (Ramamoorthi & Hanrahan)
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
  // normal in eye space
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x;
  float y = n.y;
  float z = n.z;

  // constants
  float k1 = 0.429043;
  float k2 = 0.511664;
  float k3 = 0.743125;
  float k4 = 0.886227;
  float k5 = 0.247708;

  // coefficients
  vec3 L00  = sh[0];
  vec3 L1m1 = sh[1];
  vec3 L10  = sh[2];
  vec3 L11  = sh[3];
  vec3 L2m2 = sh[4];
  vec3 L2m1 = sh[5];
  vec3 L20  = sh[6];
  vec3 L21  = sh[7];
  vec3 L22  = sh[8];

  // polynomials
  float pxx_yy = x * x - y * y;
  float pzz = z * z;
  float pxy = x * y;
  float pxz = x * z;
  float pyz = y * z;

  vec3 term1 = k1 * L22 * pxx_yy;
  vec3 term2 = k3 * L20 * pzz;
  vec3 term3 = k4 * L00;
  vec3 term4 = k5 * L20;
  vec3 term5 = 2.0 * k1 * (L2m2 * pxy + L21 * pxz + L2m1 * pyz);
  vec3 term6 = 2.0 * k2 * (L11 * x + L1m1 * y + L10 * z);

  vec3 E = term1 + term2 + term3 - term4 + term5 + term6;

  idiff = kdiff * E;
  gl_Position = mc * pv;
}
