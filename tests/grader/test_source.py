from __future__ import annotations

import pytest

from grader.errors import RejectedSource
from grader.source.decode import decode_shader, non_ascii_outside_comments


def test_crlf_and_lone_cr_become_newlines_without_losing_lines() -> None:
    source = decode_shader(b"a\r\nb\rc\nd", max_bytes=100)
    assert source.lines == ["a", "b", "c", "d"]


def test_bom_is_stripped_with_a_warning() -> None:
    source = decode_shader(b"\xef\xbb\xbf#version 410 core\n", max_bytes=100)
    assert source.text.startswith("#version")
    assert [w.line for w in source.warnings] == [1]


def test_comments_are_made_ascii_for_the_compiler_only() -> None:
    text = "int a; // 日本語\n/* ブロック\n続き */ int b;\n"
    source = decode_shader(text.encode("utf-8"), max_bytes=1000)
    compiled = source.compiler_text()
    assert compiled.isascii()
    assert compiled.count("\n") == text.count("\n")
    assert "int a;" in compiled and "int b;" in compiled
    assert source.text == text


def test_non_ascii_outside_comments_is_located() -> None:
    text = "// ok 日本\nfloat x\u3000= 1.0;\n"
    assert non_ascii_outside_comments(text) == [(2, "\u3000")]


def test_limit_counts_bytes() -> None:
    with pytest.raises(RejectedSource) as caught:
        decode_shader(b"x" * 101, max_bytes=100)
    assert "101" in caught.value.message.en and "101" in caught.value.message.ja
