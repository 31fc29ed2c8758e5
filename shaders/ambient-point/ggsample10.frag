#version 410 core
//
// The course's fixed fragment shader: it writes the vertex shader's idiff as is.
//
in vec3 idiff;
layout (location = 0) out vec4 fc;

void main(void)
{
  fc = vec4(idiff, 1.0);
}
