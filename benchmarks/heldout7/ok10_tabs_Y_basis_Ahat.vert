#version 410 core
// heldout: pass
// why: the real SH basis Y_lm (0.282095, 0.488603, 1.092548, 0.315392 (3z^2 - 1), 0.546274) times the band weights pi, 2pi/3, pi/4; tabs
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float PI = 3.14159265;

void main(void)
{
	vec3 n = normalize((mg * nv).xyz);
	float x = n.x, y = n.y, z = n.z;

	// basis functions
	float Y00 = 0.282095;
	float Y1m1 = 0.488603 * y;
	float Y10 = 0.488603 * z;
	float Y11 = 0.488603 * x;
	float Y2m2 = 1.092548 * x * y;
	float Y2m1 = 1.092548 * y * z;
	float Y20 = 0.315392 * (3.0 * z * z - 1.0);
	float Y21 = 1.092548 * x * z;
	float Y22 = 0.546274 * (x * x - y * y);

	// band weights A_l
	float A0 = PI;
	float A1 = 2.0 * PI / 3.0;
	float A2 = PI / 4.0;

	vec3 E = A0 * sh[0] * Y00
		+ A1 * (sh[1] * Y1m1 + sh[2] * Y10 + sh[3] * Y11)
		+ A2 * (sh[4] * Y2m2 + sh[5] * Y2m1 + sh[6] * Y20 + sh[7] * Y21 + sh[8] * Y22);

	idiff = kdiff * E;
	gl_Position = mc * pv;
}
