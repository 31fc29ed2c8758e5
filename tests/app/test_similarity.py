"""Similar submissions without the service: what counts as the student's own code and
which pairs are found (app.similarity over copydetect and pygments)."""

from __future__ import annotations

from pathlib import Path

from app.similarity import Document, own_lines, similar_pairs
from tests.utils.web import EXAMPLES, ROOT

SIMILAR = Path(__file__).resolve().parent / "similar"
TEMPLATE = (ROOT / "shaders" / "ggsample10" / "template.vert").read_text()


def doc(name: str, text: str, owner: str | None = None) -> Document:
    return Document(id=name, filename=name, owner=owner or name, text=text)


def shader(name: str) -> str:
    return (SIMILAR / name).read_text()


def test_template_lines_are_not_the_students_own() -> None:
    own = own_lines(shader("polynomial.vert"), TEMPLATE)
    assert "uniform vec3 sh[10];" not in own and "gl_Position = mc * pv;" not in own
    assert "k4 * sh[0]" in own
    # the same line re-indented is still the template's
    assert own_lines("    uniform   mat4 mw;\n", TEMPLATE).strip() == ""


def test_a_renamed_recommented_reformatted_copy_is_found() -> None:
    pairs = similar_pairs(
        [doc("a", shader("polynomial.vert")), doc("b", shader("polynomial-renamed.vert"))], TEMPLATE, 0.8
    )
    assert len(pairs) == 1 and pairs[0].similarity >= 0.9


def test_independently_written_correct_shaders_are_not_paired() -> None:
    # Three correct answers by different hands: two of the same polynomial form (the
    # course's example and ours), one the matrix form.  They share the formula's numbers
    # but not their code.
    documents = [
        doc("poly", shader("polynomial.vert")),
        doc("matrix", shader("matrix-form.vert")),
        doc("example", (EXAMPLES / "ggsample10.vert").read_text()),
    ]
    assert similar_pairs(documents, TEMPLATE, 0.8) == []
    everything = similar_pairs(documents, TEMPLATE, 0.0)
    assert everything and max(p.similarity for p in everything) < 0.5


def test_the_template_itself_and_one_line_changes_are_no_finding() -> None:
    one_line = TEMPLATE.replace("idiff = max(dot(n, l), 0.0) * kdiff * ldiff;", "idiff = kdiff * sh[0];")
    documents = [doc("t1", TEMPLATE), doc("t2", TEMPLATE), doc("o1", one_line), doc("o2", one_line)]
    assert similar_pairs(documents, TEMPLATE, 0.0) == []


def test_two_files_of_one_participant_are_no_pair() -> None:
    text = shader("polynomial.vert")
    mine = [doc("v1", text, owner="101"), doc("v2", text, owner="101")]
    assert similar_pairs(mine, TEMPLATE, 0.8) == []
    theirs = [doc("v1", text, owner="101"), doc("v2", text, owner="102")]
    assert [p.similarity for p in similar_pairs(theirs, TEMPLATE, 0.8)] == [1.0]


def test_a_short_answer_inside_a_long_one_is_not_a_copy_of_it() -> None:
    # min of the two coverages: the long file shares only a part of itself
    long = shader("polynomial.vert")
    short = TEMPLATE.replace(
        "idiff = max(dot(n, l), 0.0) * kdiff * ldiff;",
        "vec3 irradiance = k1 * sh[8] * (n.x * n.x - n.y * n.y) + k3 * sh[6] * n.z * n.z;\n"
        "  const float k1 = 0.429043;\n  const float k3 = 0.743125;\n  idiff = kdiff * irradiance;",
    )
    assert similar_pairs([doc("long", long), doc("short", short)], TEMPLATE, 0.8) == []


def test_undecodable_or_empty_text_is_harmless() -> None:
    documents = [doc("empty", ""), doc("junk", "\x00\ufffd" * 50), doc("poly", shader("polynomial.vert"))]
    assert similar_pairs(documents, TEMPLATE, 0.0) == []
