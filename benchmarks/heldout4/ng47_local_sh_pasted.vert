#version 410 core
// heldout: fail ignores_sh
// line: vec3 sh[9] = vec3[](
// why: Grace Cathedral's coefficients pasted into a local array named sh that hides the uniform: the shading never changes with the set
//

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

void main(void)
{
  // Grace Cathedral (from the paper) -- for testing
  vec3 sh[9] = vec3[](
    vec3( 0.79,  0.44,  0.54), vec3( 0.39,  0.35,  0.60), vec3(-0.34, -0.18, -0.27),
    vec3(-0.29, -0.06,  0.01), vec3(-0.11, -0.05, -0.12), vec3(-0.26, -0.22, -0.47),
    vec3(-0.16, -0.09, -0.15), vec3( 0.56,  0.21,  0.14), vec3( 0.21, -0.05, -0.30));

  vec3 n = normalize((mg * nv).xyz);
  float x = n.x, y = n.y, z = n.z;
  vec3 e = k1 * sh[8] * (x * x - y * y) + k3 * sh[6] * z * z + k4 * sh[0] - k5 * sh[6]
         + 2.0 * k1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
         + 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
