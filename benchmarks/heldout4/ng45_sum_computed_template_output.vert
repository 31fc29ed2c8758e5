#version 410 core
// heldout: fail template_unchanged
// line: idiff = max(dot(n, l), 0.0) * kdiff * ldiff;
// why: the irradiance e is computed, but the output line is still the template's point-light Lambert shading
//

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

const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

void main(void)
{
  vec4 p = mw * pv;
  vec3 n = normalize((mg * nv).xyz);
  vec3 l = normalize((pl * p.w - p * pl.w).xyz);

  float x = n.x, y = n.y, z = n.z;
  vec3 e = k1 * sh[8] * (x * x - y * y) + k3 * sh[6] * z * z + k4 * sh[0] - k5 * sh[6]
         + 2.0 * k1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z);

  idiff = max(dot(n, l), 0.0) * kdiff * ldiff;
  gl_Position = mc * pv;
}
