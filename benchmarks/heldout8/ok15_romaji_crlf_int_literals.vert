#version 410 core
// heldout: pass
// why: romaji names, CRLF, integer literals in products, k3 derived as 3 * k5 in the source

const vec3 kakusan = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float teisu1 = 0.429043;
const float teisu2 = 0.511664;
const float teisu5 = 0.247708;
const float teisu3 = 3 * teisu5;   // 0.743124 (スライドは 0.743125)
const float teisu4 = 0.886227;

void main(void)
{
  vec3 housen = normalize((mg * nv).xyz);
  float x = housen.x;
  float y = housen.y;
  float z = housen.z;

  vec3 shoudo = teisu4 * sh[0] - teisu5 * sh[6];
  shoudo += 2 * teisu2 * (sh[3] * x + sh[1] * y + sh[2] * z);
  shoudo += 2 * teisu1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z);
  shoudo += teisu3 * sh[6] * z * z;
  shoudo += teisu1 * sh[8] * (x * x - y * y);

  idiff = kakusan * shoudo;
  gl_Position = mc * pv;
}
