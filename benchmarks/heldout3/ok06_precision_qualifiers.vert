#version 410 core
// heldout: pass
// why: precision qualifiers written as in OpenGL ES (legal, no effect in desktop GLSL), highp on every local, the template's light code kept but unused.

precision highp float;
precision highp int;

// light
const highp vec4 pl = vec4(3.0, 4.0, 5.0, 1.0);
const highp vec3 ldiff = vec3(1.0, 1.0, 1.0);

// material
const highp vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in highp vec4 pv;
layout (location = 1) in highp vec4 nv;

uniform highp mat4 mw;
uniform highp mat4 mc;
uniform highp mat4 mg;
uniform highp vec3 sh[10];

out highp vec3 idiff;

void main(void)
{
  highp vec4 p = mw * pv;
  highp vec3 n = normalize((mg * nv).xyz);
  highp vec3 l = normalize((pl * p.w - p * pl.w).xyz);   // not used any more

  highp float x = n.x, y = n.y, z = n.z;
  highp vec3 e = 0.429043 * sh[8] * (x * x - y * y)
               + 0.743125 * sh[6] * z * z
               + 0.886227 * sh[0]
               - 0.247708 * sh[6]
               + 0.858086 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
               + 1.023328 * (sh[3] * x + sh[1] * y + sh[2] * z);
  idiff = kdiff * e;
  gl_Position = mc * pv;
}
