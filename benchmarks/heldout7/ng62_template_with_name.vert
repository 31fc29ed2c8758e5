#version 410 core
// heldout: fail template_unchanged
// line: idiff = max(dot(n, l), 0.0) * kdiff * ldiff;
// why: the template handed in with only a name added (the student uploaded the wrong file)
//
// ggsample10 - student 21T1234 Yamada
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

void main(void)
{
  vec4 p = mw * pv;
  vec3 n = normalize((mg * nv).xyz);
  vec3 l = normalize((pl * p.w - p * pl.w).xyz);
  idiff = max(dot(n, l), 0.0) * kdiff * ldiff;
  gl_Position = mc * pv;
}
