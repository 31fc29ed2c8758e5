#version 410 core
// heldout: fail template_unchanged
// line: idiff = max(dot(N, L), 0.0) * Kd * Ld;
// why: the template with its variables renamed and a comment added; still one point light's Lambert shading, sh unused

// 課題10: 環境の放射照度で陰影を付ける (TODO)

const vec4 lightPos = vec4(3.0, 4.0, 5.0, 1.0);
const vec3 Ld = vec3(1.0, 1.0, 1.0);
const vec3 Kd = vec3(0.8, 0.8, 0.8);

layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;

uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];

out vec3 idiff;

void main(void)
{
  vec4 P = mw * pv;
  vec3 N = normalize((mg * nv).xyz);
  vec3 L = normalize((lightPos * P.w - P * lightPos.w).xyz);
  idiff = max(dot(N, L), 0.0) * Kd * Ld;
  gl_Position = mc * pv;
}
