#version 410 core
//
// The fixed vertex shader: it hands the fragment shader the eye-space normal and
// position.  The normal is not unit after interpolation: normalize it per pixel.
//
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;

out vec3 n;  // eye-space normal
out vec4 p;  // eye-space position

void main(void)
{
  p = mw * pv;
  n = (mg * nv).xyz;
  gl_Position = mc * pv;
}
