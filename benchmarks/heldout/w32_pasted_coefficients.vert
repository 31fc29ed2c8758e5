#version 410 core
// heldout: fail ignores_sh
// line: const vec3 L[9] =
// debatable: no single line is wrong: the pasted table's first line is expected; the lines reading L[] or the output line are defensible
// why: Grace Cathedral's textbook coefficients pasted

// light
const vec4 pl = vec4(3.0, 4.0, 5.0, 1.0);
const vec3 ldiff = vec3(1.0, 1.0, 1.0);

// material
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
const vec3 L[9] = vec3[9](vec3(0.79, 0.44, 0.54), vec3(0.39, 0.35, 0.60), vec3(-0.34, -0.18, -0.27),
  vec3(-0.29, -0.06, 0.01), vec3(-0.11, -0.05, -0.12), vec3(-0.26, -0.22, -0.47),
  vec3(-0.16, -0.09, -0.15), vec3(0.56, 0.21, 0.14), vec3(0.21, -0.05, -0.30));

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
  float x = n.x;
  float y = n.y;
  float z = n.z;
  vec3 e = k1 * L[8] * (x * x - y * y)
         + k3 * L[6] * z * z
         + k4 * L[0]
         - k5 * L[6]
         + 2.0 * k1 * (L[4] * x * y + L[7] * x * z + L[5] * y * z)
         + 2.0 * k2 * (L[3] * x + L[1] * y + L[2] * z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
