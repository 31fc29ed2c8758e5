#version 410 core
// my homework 10 (SH lighting)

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

void main(void)
{
  vec3 nrm = normalize((mg * nv).xyz);   /* unit normal */
  const float A = 0.429043;
  const float B = 0.511664;
  const float C = 0.743125;
  const float D = 0.886227;
  const float F = 0.247708;
  vec3 E = A*sh[8]*(nrm.x*nrm.x - nrm.y*nrm.y) + C*sh[6]*nrm.z*nrm.z + D*sh[0] - F*sh[6]
    + 2.0*A*(sh[4]*nrm.x*nrm.y + sh[7]*nrm.x*nrm.z + sh[5]*nrm.y*nrm.z)
    + 2.0*B*(sh[3]*nrm.x + sh[1]*nrm.y + sh[2]*nrm.z);
  idiff = kdiff * E;      // colour
  gl_Position = mc * pv;
}
