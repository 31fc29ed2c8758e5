#version 410 core
// heldout: fail uses_sh9
// line: x * k1 * sh[9]
// why: the x^2 part of the L22 term reads sh[9], which is not a coefficient
//
// ggsample10: SH irradiance, nested by axis (each bracket is what multiplies x, y or z)
//

const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

const float k1 = 0.429043;
const float k2 = 0.511664;
const float k3 = 0.743125;
const float k4 = 0.886227;
const float k5 = 0.247708;

void main(void)
{
	vec3 n = normalize((mg * nv).xyz);
	float x = n.x;
	float y = n.y;
	float z = n.z;

	// E(n) = const + x * (...) + y * (...) + z * (...): every term of the slide once
	vec3 e = k4 * sh[0] - k5 * sh[6]
		+ x * (2.0 * k2 * sh[3] + x * k1 * sh[9] + y * 2.0 * k1 * sh[4] + z * 2.0 * k1 * sh[7])
		+ y * (2.0 * k2 * sh[1] - y * k1 * sh[8] + z * 2.0 * k1 * sh[5])
		+ z * (2.0 * k2 * sh[2] + z * k3 * sh[6]);

	idiff = kdiff * e;
	gl_Position = mc * pv;
}
