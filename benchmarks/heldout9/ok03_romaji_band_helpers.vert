#version 410 core
// heldout: pass
// why: one helper per band, romaji names, coefficients passed as parameters

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

vec3 reiji(vec3 L00, vec3 L20)
{
  return 0.886227 * L00 - 0.247708 * L20;
}

vec3 ichiji(vec3 L1m1, vec3 L10, vec3 L11, vec3 housen)
{
  return 2.0 * 0.511664 * (L11 * housen.x + L1m1 * housen.y + L10 * housen.z);
}

vec3 niji(vec3 L2m2, vec3 L2m1, vec3 L20, vec3 L21, vec3 L22, vec3 housen)
{
  float x = housen.x, y = housen.y, z = housen.z;
  return 0.429043 * L22 * (x * x - y * y)
       + 0.743125 * L20 * z * z
       + 2.0 * 0.429043 * (L2m2 * x * y + L21 * x * z + L2m1 * y * z);
}

void main(void)
{
  vec3 housen = normalize((mg * nv).xyz);
  vec3 shoudo = reiji(sh[0], sh[6])
              + ichiji(sh[1], sh[2], sh[3], housen)
              + niji(sh[4], sh[5], sh[6], sh[7], sh[8], housen);
  idiff = kdiff * shoudo;
  gl_Position = mc * pv;
}
