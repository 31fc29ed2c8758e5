#version 410 core
// heldout: fail uninitialized_read
// line: vec3 shoudo;
// why: the accumulator declared without a value and every term added with +=

const vec3 kakusan = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;

void main(void)
{
  const float teisu1 = 0.429043, teisu2 = 0.511664, teisu3 = 0.743125, teisu4 = 0.886227, teisu5 = 0.247708;
  vec3 housen = normalize((mg * nv).xyz);
  float x = housen.x, y = housen.y, z = housen.z;

  vec3 shoudo;
  shoudo += teisu4 * sh[0];
  shoudo -= teisu5 * sh[6];
  shoudo += teisu3 * sh[6] * z * z;
  shoudo += teisu1 * sh[8] * (x * x - y * y);
  shoudo += 2.0 * teisu1 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z);
  shoudo += 2.0 * teisu2 * (sh[3] * x + sh[1] * y + sh[2] * z);

  idiff = kakusan * shoudo;
  gl_Position = mc * pv;
}
