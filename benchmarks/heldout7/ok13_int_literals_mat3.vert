#version 410 core
// heldout: pass
// why: `2 * k1` with integer literals, the normal through mat3(mg), k5 times (3z^2 - 1)
const vec3 kdiff = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

void main()
{
    const float k1 = 0.429043;
    const float k2 = 0.511664;
    const float k4 = 0.886227;
    const float k5 = 0.247708;

    vec3 n = normalize(mat3(mg) * nv.xyz);

    vec3 e = k4 * sh[0];
    e += 2 * k2 * (sh[3] * n.x + sh[1] * n.y + sh[2] * n.z);
    e += 2 * k1 * (sh[4] * n.x * n.y + sh[5] * n.y * n.z + sh[7] * n.z * n.x);
    e += k1 * sh[8] * (n.x * n.x - n.y * n.y);
    e += k5 * sh[6] * (3 * n.z * n.z - 1);

    idiff = kdiff * e;
    gl_Position = mc * pv;
}
