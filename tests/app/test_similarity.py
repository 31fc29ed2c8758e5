"""Similar submissions without the service: what counts as the student's own code, the
canonical form of its statements, and which pairs are found (app.similarity over
pygments' GLSL tokens)."""

from __future__ import annotations

from pathlib import Path

import pytest

from app.similarity import Document, similar_pairs
from app.similarity_tokens import global_names, read_shader, split_comments
from tests.utils.web import EXAMPLES, ROOT

SIMILAR = Path(__file__).resolve().parent / "similar"
TEMPLATE = (ROOT / "shaders" / "ggsample10" / "template.vert").read_text()
KEEP = global_names(TEMPLATE)


def doc(name: str, text: str, owner: str | None = None) -> Document:
    return Document(id=name, filename=name, owner=owner or name, text=text)


def shader(name: str) -> str:
    return (SIMILAR / name).read_text()


def canonical(body: str) -> tuple[str, ...]:
    return read_shader("void main(void)\n{\n" + body + "\n}\n", KEEP).statements


def test_the_templates_interface_keeps_its_names_and_locals_do_not() -> None:
    assert {"sh", "kdiff", "idiff", "pv", "nv", "mc", "mg", "mw"} <= KEEP
    assert "n" not in KEEP and "p" not in KEEP  # the template's locals are renamed like any
    assert canonical("vec3 n = normalize((mg * nv).xyz);") == canonical("vec3 nrm=normalize( (mg*nv).xyz );")
    # GLSL's own functions and the swizzles are not names of the student's
    assert canonical("vec3 n = nv.xyz; float d = dot(n, n.xyz);")[2] == "float V = dot ( V , V . xyz )"


@pytest.mark.parametrize(
    ("one", "other"),
    [
        ("e = a * b + c;", "e = c + b * a;"),  # a sum's terms and a product's factors
        ("e = x * x - y * y;", "e = -y * y + x * x;"),  # the sign goes with its term
        ("e = 2.0 * k * (s[3] * x + s[1] * y);", "e = (y * s[1] + s[3] * x) * k * 2.;"),
        ("e = k / d * f;", "e = f * k / d;"),
        ("float w = 2 * v;", "float w = 2.0f * v;"),  # numbers by value
    ],
)
def test_reordered_sums_and_products_read_the_same(one: str, other: str) -> None:
    assert canonical(one) == canonical(other)


@pytest.mark.parametrize(
    ("one", "other"),
    [
        ("e = a * b + c;", "e = a + b * c;"),  # not the same expression
        ("e = a - b;", "e = a + b;"),
        ("e = k / d;", "e = d / k;"),
        ("e = sh[8];", "e = sh[6];"),  # the coefficient read is what the line does
        ("e = max(a, 0.0);", "e = min(a, 0.0);"),
    ],
)
def test_different_expressions_stay_different(one: str, other: str) -> None:
    assert canonical(one) != canonical(other)


def test_comments_are_cut_in_one_pass_and_kept_aside() -> None:
    code, comments = split_comments("a; // one\n/* two\n lines */ b; /*x/*x/*x")
    assert code.split() == ["a;", "b;"]
    assert comments == ["one", "two lines", "x/*x/*x"]
    # pygments' own comment rule is quadratic on this; the cut before it is not
    assert split_comments("/*x" * 20000)[0].strip() == ""


# Copies disguised every way the issue lists, each against the original (polynomial.vert)
DISGUISES = [
    "uncommented-renamed.vert",  # comments deleted, four variables renamed: 0.737 before
    "polynomial-renamed.vert",  # renamed, recommented, reformatted
    "swapped.vert",  # independent statements swapped, a sum's terms and factors reordered
]


@pytest.mark.parametrize("disguised", DISGUISES)
def test_a_disguised_copy_scores_as_a_copy(disguised: str) -> None:
    pairs = similar_pairs([doc("a", shader("polynomial.vert")), doc("b", shader(disguised))], TEMPLATE, 0.8)
    assert len(pairs) == 1 and pairs[0].similarity >= 0.9


def test_a_copy_with_a_line_added_is_shown_below_one() -> None:
    original = shader("polynomial.vert")
    added = original.replace("  idiff = kdiff", "  irradiance = max(irradiance, vec3(0.0));\n  idiff = kdiff")
    [pair] = similar_pairs([doc("a", original), doc("b", added)], TEMPLATE, 0.8)
    assert 0.9 <= pair.similarity < 1.0
    assert pair.similarity == round(pair.similarity, 3)  # three decimals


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
    assert len(everything) == 3 and max(p.similarity for p in everything) < 0.5


def test_each_pair_carries_the_class_median_and_what_is_unusual() -> None:
    original = shader("polynomial.vert")
    copy = "// SH lighting, by the book of Ramamoorthi\n" + shader("uncommented-renamed.vert")
    documents = [
        Document(
            "1", "a.vert", "1207", "// SH lighting, by the book of Ramamoorthi\n" + original, "山田 太郎"
        ),
        Document("2", "b.vert", "1342", copy, "佐藤 花子"),
        Document("3", "c.vert", "1519", shader("matrix-form.vert"), "Béatrice Müller"),
        Document("4", "d.vert", "1588", (EXAMPLES / "ggsample10.vert").read_text(), "田中 一郎"),
    ]
    everything = similar_pairs(documents, TEMPLATE, 0.0)
    assert len(everything) == 6
    values = sorted(p.similarity for p in everything)
    median = (values[2] + values[3]) / 2
    assert len({p.class_median for p in everything}) == 1  # one figure for the class
    assert everything[0].class_median == pytest.approx(median, abs=0.0011)
    top = everything[0]
    assert (top.name_a, top.name_b, top.participant_a, top.participant_b) == (
        "山田 太郎",
        "佐藤 花子",
        "1207",
        "1342",
    )
    assert top.similarity == 1.0 and top.class_median < 0.5
    assert top.shared_comments == ("sh lighting, by the book of ramamoorthi",)
    # most of what they share only they have; the rest (the formula's common terms) the
    # course's example has too
    assert 0.5 < top.unusual < 1.0


def test_the_template_itself_and_one_line_changes_are_no_finding() -> None:
    one_line = TEMPLATE.replace("idiff = max(dot(n, l), 0.0) * kdiff * ldiff;", "idiff = kdiff * sh[0];")
    # the template with its comments deleted is still the template
    bare = split_comments(TEMPLATE)[0].replace("#version 410 core", "")
    documents = [doc("t1", TEMPLATE), doc("t2", TEMPLATE), doc("o1", one_line), doc("o2", one_line)]
    assert similar_pairs([*documents, doc("bare", bare)], TEMPLATE, 0.0) == []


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


@pytest.mark.parametrize(
    "text",
    [
        "void main(){ x = " + "(" * 3000 + "a" + ")" * 3000 + "; }",  # nested past any recursion
        "void main(){ x = " + "(" * 6000,  # never closed
        ")" * 6000 + "]" * 1000,  # closed, never opened
        "/*x" * 21000,  # pygments' quadratic comment
    ],
)
def test_pathological_sources_compare_without_failing(text: str) -> None:
    assert similar_pairs([doc("a", text), doc("b", text)], TEMPLATE, 0.8) == []
    assert read_shader(text, KEEP).statements is not None


def test_a_long_sum_is_compared_like_a_short_one() -> None:
    text = "void main(){ x = " + " + ".join(f"a{i} * b" for i in range(2000)) + "; }"
    reordered = "void main(){ x = " + " + ".join(f"b * a{i}" for i in reversed(range(2000))) + "; }"
    assert [p.similarity for p in similar_pairs([doc("a", text), doc("b", reordered)], TEMPLATE, 0.8)] == [
        1.0
    ]
