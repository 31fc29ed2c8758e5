#version 410 core
// heldout: fail term_mismatch
// line: + c5 * L20
// why: the k5 (c5) correction added instead of subtracted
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
	const float c1 = 0.429043;
	const float c2 = 0.511664;
	const float c3 = 0.743125;
	const float c4 = 0.886227;
	const float c5 = 0.247708;

	vec3 n = normalize((mg * nv).xyz);
	float x = n.x;
	float y = n.y;
	float z = n.z;

	vec3 L00 = sh[0];
	vec3 L1m1 = sh[1];
	vec3 L10 = sh[2];
	vec3 L11 = sh[3];
	vec3 L2m2 = sh[4];
	vec3 L2m1 = sh[5];
	vec3 L20 = sh[6];
	vec3 L21 = sh[7];
	vec3 L22 = sh[8];

	vec3 E = c1 * L22 * (x * x - y * y)
		+ c3 * L20 * z * z
		+ c4 * L00
		+ c5 * L20
		+ 2.0 * c1 * (L2m2 * x * y + L21 * x * z + L2m1 * y * z)
		+ 2.0 * c2 * (L11 * x + L1m1 * y + L10 * z);

	idiff = kdiff * E;
	gl_Position = mc * pv;
}
