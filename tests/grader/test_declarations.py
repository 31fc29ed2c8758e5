"""Where the student's file declares what a link or upload error is about
(grader.source.declarations), and a vector component read before it is set
(grader.source.unset_components): read from the text, the student's own lines."""

from __future__ import annotations

from grader.source.declarations import declaration, linked_declaration, uniform_declaration
from grader.source.unset_components import unset_component_reads

HEADER = """#version 410 core
/* out vec3 idiff; in the template */
layout (location = 0) in vec4 pv;
uniform mat4 mw, mc,
             mg;
uniform highp vec4 sh[10]; // was vec3
layout (location = 0) smooth out vec4 idiff;
"""


def test_a_declaration_is_found_past_comments_qualifiers_and_lists() -> None:
    found = declaration(HEADER, "out", "idiff")
    assert found is not None and (found.line, found.type) == (7, "vec4")
    assert "smooth out vec4 idiff;" in found.text
    sh = declaration(HEADER, "uniform", "sh")
    assert sh is not None and (sh.line, sh.type) == (6, "vec4") and "//" not in sh.text
    mc = declaration(HEADER, "uniform", "mc")
    assert mc is not None and (mc.line, mc.type) == (4, "mat4")
    assert declaration(HEADER, "in", "idiff") is None and declaration(HEADER, "uniform", "kdiff") is None


def test_the_link_log_and_the_upload_error_name_the_declaration() -> None:
    log = (
        "error: vertex shader output `idiff' declared as type `vec4', but fragment shader input "
        "declared as type `vec3'"
    )
    found = linked_declaration(log, HEADER, "vertex")
    assert found is not None and found[0].line == 7 and found[1] == "vec3"
    assert linked_declaration("error: something else", HEADER, "vertex") is None
    sh = uniform_declaration("uniform sh: invalid uniform size", HEADER)
    assert sh is not None and sh.line == 6
    assert uniform_declaration("not about a uniform", HEADER) is None


BODY = """void main(void)
{
  vec3 n = normalize(nv.xyz);
  vec3 m;
  m.x = n.x;
  m.y = n.y;
  float a = m.x * m.y;
  float b = m.z;
  vec3 whole;
  whole = n;
  float c = whole.z;
  vec3 passed;
  fill(passed);
  float d = passed.z;
  vec4 q;
  q.xyz = n;
  float e = q.x + q.w;
}
"""


def test_a_component_never_set_is_found_and_only_that() -> None:
    found = unset_component_reads(BODY)
    assert [(r.name, r.component, r.declared, r.line) for r in found] == [
        ("m", "z", 4, 8),
        ("q", "w", 15, 17),
    ]
