#version 150 core
#extension GL_ARB_explicit_attrib_location : enable
// heldout: pass
// why: the older template's header with sh[9], vec3(mg * nv), integer literals 2 * K1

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
uniform vec3 sh[9];

// to the fragment shader
out vec3 idiff;

const float K1 = 0.429043;
const float K2 = 0.511664;
const float K3 = 0.743125;
const float K4 = 0.886227;
const float K5 = 0.247708;

void main(void)
{
  vec3 n = normalize(vec3(mg * nv));
  vec3 e = K4 * sh[0] - K5 * sh[6] + K3 * sh[6] * n.z * n.z
         + 2 * K2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z)
         + K1 * sh[8] * (n.x * n.x - n.y * n.y)
         + 2 * K1 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.x * n.z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
