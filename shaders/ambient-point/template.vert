#version 410 core
//
// Starting point: one point light.  Add the ambient term kamb * lamb and the second
// light pl[1] with colour ldiff[1].
//

// lights (eye space)
const vec3 lamb = vec3(0.1, 0.1, 0.15);
const vec4 pl[2] = vec4[](vec4(3.0, 4.0, 5.0, 1.0), vec4(-4.0, -1.0, 2.0, 1.0));
const vec3 ldiff[2] = vec3[](vec3(1.0, 0.9, 0.8), vec3(0.3, 0.4, 0.6));

// material
const vec3 kamb = vec3(0.8, 0.8, 0.8);
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;

out vec3 idiff;

void main(void)
{
  vec4 p = mw * pv;
  vec3 n = normalize((mg * nv).xyz);
  vec3 l = normalize((pl[0] * p.w - p * pl[0].w).xyz);
  idiff = max(dot(n, l), 0.0) * kdiff * ldiff[0];
  gl_Position = mc * pv;
}
