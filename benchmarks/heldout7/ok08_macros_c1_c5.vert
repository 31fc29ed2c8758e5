#version 410 core
// heldout: pass
// why: macros for the slide's c1..c5 and for the coefficients
#define C1 0.429043
#define C2 0.511664
#define C3 0.743125
#define C4 0.886227
#define C5 0.247708

#define L00  sh[0]
#define L1m1 sh[1]
#define L10  sh[2]
#define L11  sh[3]
#define L2m2 sh[4]
#define L2m1 sh[5]
#define L20  sh[6]
#define L21  sh[7]
#define L22  sh[8]

#define SQ(a) ((a) * (a))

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
	vec3 E = C1 * L22 * (SQ(n.x) - SQ(n.y)) + C3 * L20 * SQ(n.z) + C4 * L00 - C5 * L20
		+ 2.0 * C1 * (L2m2 * n.x * n.y + L21 * n.x * n.z + L2m1 * n.y * n.z)
		+ 2.0 * C2 * (L11 * n.x + L1m1 * n.y + L10 * n.z);
	idiff = kdiff * E;
	gl_Position = mc * pv;
}
