#version 410 core
// heldout: pass
// why: constants derived exactly from pi, romaji identifiers
//
// kankyou shoumei (SH) no houshashoudo
//
const vec3 kakusan = vec3(0.8, 0.8, 0.8);   // kdiff

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float enshuuritsu = 3.141592653589793;

void main(void)
{
  vec3 housen = normalize((mg * nv).xyz);
  float x = housen.x, y = housen.y, z = housen.z;

  float teisuu1 = (enshuuritsu / 4.0) * 0.25 * sqrt(15.0 / enshuuritsu);
  float teisuu2 = 0.5 * (2.0 * enshuuritsu / 3.0) * sqrt(3.0 / (4.0 * enshuuritsu));
  float teisuu3 = (enshuuritsu / 4.0) * 0.75 * sqrt(5.0 / enshuuritsu);
  float teisuu4 = sqrt(enshuuritsu) / 2.0;
  float teisuu5 = (enshuuritsu / 4.0) * 0.25 * sqrt(5.0 / enshuuritsu);

  vec3 shoudo = teisuu1 * sh[8] * (x * x - y * y)
              + teisuu3 * sh[6] * z * z
              + teisuu4 * sh[0]
              - teisuu5 * sh[6]
              + 2.0 * teisuu1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
              + 2.0 * teisuu2 * (sh[3] * x + sh[1] * y + sh[2] * z);

  idiff = kakusan * shoudo;
  gl_Position = mc * pv;
}
