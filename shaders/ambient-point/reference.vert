#version 410 core
//
// The expected answer: ambient light plus two point lights, Lambert's cosine law
// for each.  Never served to students.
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
  vec3 i = kamb * lamb;
  for (int k = 0; k < 2; ++k)
  {
    vec3 l = normalize((pl[k] * p.w - p * pl[k].w).xyz);
    i += max(dot(n, l), 0.0) * kdiff * ldiff[k];
  }
  idiff = i;
  gl_Position = mc * pv;
}
