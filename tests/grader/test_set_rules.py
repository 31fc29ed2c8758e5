"""The one parser of instructor coefficient sets: bytes in, checked sets or one
bilingual problem out, the same rules for an upload, a projected probe and a stored set."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from grader import (
    InvalidSets,
    SceneError,
    check_instructor_sets,
    load_coefficient_sets,
    parse_instructor_sets,
    set_problem,
)
from grader.config import SHADERS_DIR

COURSE = SHADERS_DIR / "ggsample10" / "shcoeff.json"


def _one_set(name: str, rows: list[list[float]]) -> bytes:
    return json.dumps({"name": name, "order": math.isqrt(len(rows)) - 1, "coefficients": rows}).encode()


def _refusal(data: bytes, rename: str | None = None) -> InvalidSets:
    with pytest.raises(InvalidSets) as caught:
        parse_instructor_sets(data, rename)
    assert caught.value.message.en and caught.value.message.ja
    return caught.value


def test_the_course_file_parses_to_its_ten_order_two_sets() -> None:
    course = load_coefficient_sets(COURSE)
    parsed = parse_instructor_sets(COURSE.read_bytes())
    assert [name for name, _ in parsed] == [s.name for s in course]
    for (_, rows), expected in zip(parsed, course, strict=True):
        assert np.array_equal(np.array(rows), expected.coefficients)


def test_a_bom_and_a_rename_are_taken_and_the_name_trimmed() -> None:
    rows = [[0.1 * i, 0.2, 0.3] for i in range(16)]  # order 3: the first nine are graded
    parsed = parse_instructor_sets(b"\xef\xbb\xbf" + _one_set("ignored", rows), rename="  夕焼け の 空 ")
    assert parsed == [("夕焼け の 空", tuple((0.1 * i, 0.2, 0.3) for i in range(9)))]


@pytest.mark.parametrize(
    "data",
    [
        b"not json",
        b"[1, 2]",
        b'{"sets": [{"name": "a"}]}',
        _one_set("x", [[1.0, 2.0]] * 9),
        "é".encode("cp1252"),
    ],
)
def test_what_is_not_a_coefficient_file_is_bad_sets(data: bytes) -> None:
    refused = _refusal(data)
    assert refused.code == "bad_sets" and refused.set_name is None
    assert "project-env" in refused.message.en


def test_order_one_is_bad_sets_naming_the_set() -> None:
    refused = _refusal(_one_set("low", [[1.0, 1.0, 1.0]] * 4))
    assert refused.code == "bad_sets" and refused.set_name == "low" and "nine" in refused.message.en


@pytest.mark.parametrize(
    ("value", "entry"),
    [("NaN", "L00 (sh[0]) red"), ("1e999", "L00 (sh[0]) red"), ("-2e4", "L00 (sh[0]) red")],
)
def test_a_coefficient_out_of_range_is_named_by_entry_and_channel(value: str, entry: str) -> None:
    rows = json.dumps([[0.5, 0.5, 0.5]] * 9)
    hot = f"[[{value}, 0, 0]" + ", [0, 0, 0]" * 8 + "]"
    data = f'{{"sets": [{{"name": "ok", "coefficients": {rows}}}, {{"name": "hot", "coefficients": {hot}}}]}}'
    refused = _refusal(data.encode())
    assert refused.code == "invalid_set" and refused.set_name == "hot"
    assert entry in refused.message.en and "赤" in refused.message.ja


@pytest.mark.parametrize("name", ["a/b", "..", "", "tab\there", "x" * 81])
def test_a_name_that_cannot_be_addressed_is_refused(name: str) -> None:
    refused = _refusal(_one_set(name, [[1.0, 1.0, 1.0]] * 9))
    assert refused.code == "invalid_set"


def test_a_projected_probe_and_a_stored_set_keep_the_same_rules() -> None:
    checked = check_instructor_sets([("probe", np.full((16, 3), 0.25))])
    assert checked == [("probe", ((0.25, 0.25, 0.25),) * 9)]
    with pytest.raises(InvalidSets):
        check_instructor_sets([("probe", np.full((9, 3), 2e4))])
    assert set_problem("fine", ((1.0, 1.0, 1.0),) * 9) is None
    assert set_problem("short", ((1.0, 1.0, 1.0),) * 8) is not None  # stored before the rules
    assert set_problem("hot", ((1e5, 1.0, 1.0),) * 9) is not None


def test_grading_refuses_a_course_file_below_order_two_with_the_same_rule(tmp_path: Path) -> None:
    path = tmp_path / "low.json"
    path.write_bytes(_one_set("low", [[1.0, 1.0, 1.0]] * 4))
    with pytest.raises(SceneError, match="nine"):
        load_coefficient_sets(path)
