#version 410 core
// coefficients pasted as constants for one environment

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

// Grace Cathedral, pasted from a textbook
const vec3 L0 = vec3(0.789080, 0.437100, 0.541610);
const vec3 L1 = vec3(0.394990, 0.349890, 0.604880);
const vec3 L2 = vec3(-0.339740, -0.182360, -0.269400);
const vec3 L3 = vec3(-0.292130, -0.055620, 0.009440);
const vec3 L4 = vec3(-0.111410, -0.050900, -0.122310);
const vec3 L5 = vec3(-0.262400, -0.224010, -0.474790);
const vec3 L6 = vec3(-0.155700, -0.094710, -0.147330);
const vec3 L7 = vec3(0.560140, 0.214440, 0.139150);
const vec3 L8 = vec3(0.212050, -0.054320, -0.303740);

void main(void)
{
  const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227, k5 = 0.247708;
  vec3 n = normalize((mg * nv).xyz);
  float x = n.x;
  float y = n.y;
  float z = n.z;
  vec3 e = k1 * L8 * (x * x - y * y) + k3 * L6 * z * z + k4 * L0 - k5 * L6
         + 2 * k1 * (L4 * x * y + L7 * x * z + L5 * y * z)
         + 2 * k2 * (L3 * x + L1 * y + L2 * z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
