#version 410 core
//
// A wrong answer (does not compile: ^ is XOR in GLSL). Diffuse shading by the SH approximation of the irradiance.
//

// material
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

// vertex attributes
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

// transforms
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;

// spherical-harmonic coefficients
uniform vec3 sh[10];

// to the fragment shader
out vec3 idiff;

const float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 e = c1 * sh[8] * (x^2 - y^2) + c3 * sh[6] * z * z + c4 * sh[0] - c5 * sh[6]
         + 2.0 * c1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 2.0 * c2 * (sh[3] * x + sh[1] * y + sh[2] * z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
