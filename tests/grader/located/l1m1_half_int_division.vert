// expect: term_mismatch @ (1 / 2) * 2.046656 * sh[1] * ny
#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

const float k1 = 0.429043, k2 = 0.511664, k3 = 0.743125, k4 = 0.886227;

void main(void)
{
  vec3 nn = normalize((mg * nv).xyz);
  float nx = nn.x, ny = nn.y, nz = nn.z;
  vec3 irr = k4 * sh[0];
  irr += (1 / 2) * 2.046656 * sh[1] * ny;
  irr += 2.0 * k2 * (sh[2] * nz + sh[3] * nx);
  irr += 2.0 * k1 * (sh[4] * nx * ny + sh[5] * ny * nz + sh[7] * nx * nz);
  irr += k3 * sh[6] * (nz * nz - 1.0 / 3.0);
  irr += k1 * sh[8] * (nx * nx - ny * ny);
  idiff = vec3(0.8, 0.8, 0.8) * irr;
  gl_Position = mc * pv;
}
