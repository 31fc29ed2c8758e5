#version 150 core
// heldout: pass
// why: a correct answer: old #version 150 header with sh[9], constants written out (2 k1 = 0.858086, 2 k2 = 1.023328), kdiff * ldiff with ldiff = (1, 1, 1); tabs, CRLF, Japanese comments
#extension GL_ARB_explicit_attrib_location : enable
//
// ggsample10 (古いテンプレート): 点光源の定数は残したまま, ldiff = (1, 1, 1)
//

// 光源
const vec4 pl = vec4(3.0, 4.0, 5.0, 1.0);
const vec3 ldiff = vec3(1.0, 1.0, 1.0);

// 材質
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;

// 球面調和関数の係数
uniform vec3 sh[9];

out vec3 idiff;

void main(void)
{
	vec3 n = normalize((mg * nv).xyz);
	float x = n.x, y = n.y, z = n.z;
	vec3 e = 0.429043 * sh[8] * (x * x - y * y)
	       + 0.743125 * sh[6] * z * z
	       + 0.886227 * sh[0]
	       - 0.247708 * sh[6]
	       + 0.858086 * (sh[4] * x * y + sh[7] * x * z + sh[5] * y * z)
	       + 1.023328 * (sh[3] * x + sh[1] * y + sh[2] * z);
	idiff = kdiff * ldiff * e;
	gl_Position = mc * pv;
}
