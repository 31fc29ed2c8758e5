#version 410 core
// heldout: fail wrong_output
// line: if (n.z < 0.0) return vec3(0.0);
// debatable: no code of the table names "black where the normal faces away"; term_mismatch (other) or nonlinear would be defensible, and the line is the early return either way
// why: the helper returns black for normals facing away from the camera (the student mixed up back-face culling with shading); the output is written everywhere but wrong on half the sphere.

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

vec3 irradiance(vec3 n)
{
  // facing away from the viewer: no light
  if (n.z < 0.0) return vec3(0.0);

  const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
  return k1 * sh[8] * (n.x * n.x - n.y * n.y) + k3 * sh[6] * n.z * n.z + k4 * sh[0] - k5 * sh[6]
       + 2.0 * k1 * (sh[4] * n.x * n.y + sh[7] * n.x * n.z + sh[5] * n.y * n.z)
       + 2.0 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
}

void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  idiff = kdiff * irradiance(n);
  gl_Position = mc * pv;
}
