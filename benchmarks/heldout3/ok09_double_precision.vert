#version 410 core
// heldout: pass
// why: the sum computed in double precision (dvec3, lf literals) and converted back to float for the output; legal in GLSL 4.10.

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const double k1 = 0.429043lf;
const double k2 = 0.511664lf;
const double k3 = 0.743125lf;
const double k4 = 0.886227lf;
const double k5 = 0.247708lf;

dvec3 L(int i)
{
  return dvec3(sh[i]);
}

void main(void)
{
  dvec3 n = dvec3(normalize((mg * nv).xyz));
  double x = n.x, y = n.y, z = n.z;
  dvec3 e = k1 * L(8) * (x * x - y * y) + k3 * L(6) * z * z + k4 * L(0) - k5 * L(6)
          + 2.0lf * k1 * (L(4) * x * y + L(7) * x * z + L(5) * y * z)
          + 2.0lf * k2 * (L(3) * x + L(1) * y + L(2) * z);
  idiff = kdiff * vec3(e);
  gl_Position = mc * pv;
}
