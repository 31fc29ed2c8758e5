#version 410 core
// heldout: pass
// why: tabs, integer literals 2 * k1 (implicit conversion in 4.10), terms summed step by step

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
	float k1 = 0.429043;
	float k2 = 0.511664;
	float k3 = 0.743125;
	float k4 = 0.886227;
	float k5 = 0.247708;

	vec3 n = normalize((mg * nv).xyz);

	vec3 e = k4 * sh[0] - k5 * sh[6];
	e += k3 * sh[6] * n.z * n.z;
	e += k1 * sh[8] * (n.x * n.x - n.y * n.y);
	e += 2 * k1 * sh[4] * n.x * n.y;
	e += 2 * k1 * sh[7] * n.x * n.z;
	e += 2 * k1 * sh[5] * n.y * n.z;
	e += 2 * k2 * sh[3] * n.x;
	e += 2 * k2 * sh[1] * n.y;
	e += 2 * k2 * sh[2] * n.z;

	idiff = kdiff * e;
	gl_Position = mc * pv;
}
