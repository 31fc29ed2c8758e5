// expect: term_mismatch @ } while (k++ < 7);
#version 410 core
const vec3 kdiff = vec3(0.8, 0.8, 0.8);
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
void main(void)
{
  vec3 v = normalize((mg * nv).xyz);
  float y[9] = float[9](0.886227, 1.023328 * v.y, 1.023328 * v.z, 1.023328 * v.x,
                        0.858086 * v.x * v.y, 0.858086 * v.y * v.z, 0.743125 * v.z * v.z - 0.247708,
                        0.858086 * v.x * v.z, 0.429043 * (v.x * v.x - v.y * v.y));
  vec3 total = vec3(0.0);
  int k = 0;
  do {
    total += y[k] * sh[k];
  } while (k++ < 7);
  idiff = kdiff * total;
  gl_Position = mc * pv;
}
