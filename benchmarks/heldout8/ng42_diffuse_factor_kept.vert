#version 410 core
// heldout: fail point_light_term
// line: idiff = diffuse * kdiff * E;
// why: the template's cosine factor is kept as a variable and multiplied with the SH irradiance

// light
const vec4 pl = vec4(3.0, 4.0, 5.0, 1.0);
const vec3 ldiff = vec3(1.0, 1.0, 1.0);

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
  vec4 p = mw * pv;
  vec3 n = normalize((mg * nv).xyz);
  vec3 l = normalize((pl * p.w - p * pl.w).xyz);
  float diffuse = max(dot(n, l), 0.0);

  float x = n.x, y = n.y, z = n.z;
  vec3 E = 0.429043 * sh[8] * (x * x - y * y) + 0.743125 * sh[6] * z * z
         + 0.886227 * sh[0] - 0.247708 * sh[6]
         + 0.858086 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 1.023328 * (sh[3] * x + sh[1] * y + sh[2] * z);

  idiff = diffuse * kdiff * E;
  gl_Position = mc * pv;
}
