#version 410 core
// heldout: pass
// why: k5 (3z^2 - 1) in place of k3 z^2 - k5 (equal to about 1e-6), tabs for indentation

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
	vec3 n = normalize((mg * nv).xyz);
	float x = n.x;
	float y = n.y;
	float z = n.z;

	vec3 band0 = 0.886227 * sh[0];
	vec3 band1 = 1.023328 * (sh[1] * y + sh[2] * z + sh[3] * x);
	vec3 band2 = 0.858086 * (sh[4] * x * y + sh[5] * y * z + sh[7] * x * z)
	           + 0.247708 * sh[6] * (3.0 * z * z - 1.0)
	           + 0.429043 * sh[8] * (x * x - y * y);

	idiff = kdiff * (band0 + band1 + band2);
	gl_Position = mc * pv;
}
