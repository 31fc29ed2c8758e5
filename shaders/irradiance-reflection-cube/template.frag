#version 410 core
//
// Starting point: diffuse shading by the SH irradiance only.  Blend in the mirror
// reflection of the environment map env:
//   colour = kdiff * (1 - kspec) * E(n) + kspec * env(r),  r = 2 (n.v) n - v
// with v the unit vector from the surface towards the eye (at the origin).
//

// material
const vec3 kdiff = vec3(0.8, 0.8, 0.8);  // albedo
const vec3 kspec = vec3(0.3, 0.3, 0.3);  // mirror reflectance R_spec

uniform vec3 sh[10];
uniform samplerCube env;  // eye-space directions

in vec3 n;  // eye-space normal (interpolated)
in vec4 p;  // eye-space position

layout (location = 0) out vec4 fc;

const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

void main(void)
{
  vec3 nn = normalize(n);
  float x = nn.x, y = nn.y, z = nn.z;
  vec3 e = k1 * sh[8] * (x * x - y * y) + k3 * sh[6] * z * z + k4 * sh[0] - k5 * sh[6]
         + 2.0 * k1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z);
  fc = vec4(kdiff * e, 1.0);
}
