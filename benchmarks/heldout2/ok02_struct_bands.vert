#version 410 core
// heldout: pass
// why: the coefficients copied into a struct named by band, one helper per band

struct Irradiance
{
  vec3 L00;
  vec3 L1m1, L10, L11;
  vec3 L2m2, L2m1, L20, L21, L22;
};

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

Irradiance loadCoefficients()
{
  Irradiance L;
  L.L00 = sh[0];
  L.L1m1 = sh[1]; L.L10 = sh[2]; L.L11 = sh[3];
  L.L2m2 = sh[4]; L.L2m1 = sh[5]; L.L20 = sh[6]; L.L21 = sh[7]; L.L22 = sh[8];
  return L;
}

vec3 band0(Irradiance L)
{
  return 0.886227 * L.L00;
}

vec3 band1(Irradiance L, vec3 n)
{
  return 1.023328 * (L.L11 * n.x + L.L1m1 * n.y + L.L10 * n.z);
}

vec3 band2(Irradiance L, vec3 n)
{
  const float c1 = 0.429043, c3 = 0.743125, c5 = 0.247708;
  return c1 * L.L22 * (n.x * n.x - n.y * n.y)
       + c3 * L.L20 * n.z * n.z - c5 * L.L20
       + 2.0 * c1 * (L.L2m2 * n.x * n.y + L.L21 * n.x * n.z + L.L2m1 * n.y * n.z);
}

void main()
{
  vec3 n = normalize((mg * nv).xyz);
  Irradiance L = loadCoefficients();
  vec3 E = band0(L) + band1(L, n) + band2(L, n);
  idiff = vec3(0.8) * E;
  gl_Position = mc * pv;
}
