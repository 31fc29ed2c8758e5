#version 410 core
// heldout: fail term_mismatch
// line: vec3 c0 = k4 * sh[1];
// why: the constant band reads sh[1] (the student counted the coefficients from 1 for this one line only); L00 is then lost and L1-1 counted twice.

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

vec3 irradiance(vec3 n)
{
  const float k1 = 0.429043;
  const float k2 = 0.511664;
  const float k3 = 0.743125;
  const float k4 = 0.886227;
  const float k5 = 0.247708;

  vec3 c0 = k4 * sh[1];
  vec3 c1 = 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
  vec3 c2 = k1 * sh[8] * (n.x * n.x - n.y * n.y) + k3 * sh[6] * n.z * n.z - k5 * sh[6]
          + 2.0 * k1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z);
  return c0 + c1 + c2;
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  idiff = kdiff * irradiance(n);
  gl_Position = mc * pv;
}
