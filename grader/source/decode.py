"""Turn the uploaded bytes of a shader into text the compiler accepts.

Students' files come from many editors: a UTF-8 byte-order mark (which Mesa rejects at
line 1), CRLF line ends, Shift_JIS comments.  All of these are graded; line numbers in
every message refer to the student's own file, so nothing here adds or removes a line.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import lru_cache

from grader.errors import RejectedSource
from grader.text import Text

_BOM = b"\xef\xbb\xbf"
_ALLOWED_CONTROLS = {"\t", "\n", "\r", "\f", "\v"}


@dataclass(frozen=True)
class ShaderSource:
    """A decoded shader: the text shown to the student and the text compiled."""

    text: str  # as the student wrote it, line ends normalised to "\n"
    encoding: str
    warnings: tuple[Text, ...] = field(default=())

    @property
    def lines(self) -> list[str]:
        return self.text.split("\n")

    def compiler_text(self) -> str:
        """The text handed to the driver: the same lines, comments reduced to ASCII.

        GLSL's character set is ASCII.  Mesa tolerates UTF-8 inside comments but not
        every driver does, so non-ASCII characters inside comments become spaces.
        Outside comments they stay, and the compiler reports them on their own line.
        `#line` directives are blanked (the line stays, empty): they renumber the
        compiler's messages, and every message must name the student's own line.
        """
        return _compiler_text(self.text)


@lru_cache(maxsize=16)
def _compiler_text(text: str) -> str:
    # One grade asks for it five times (compile, the verdict by meaning's variants, the
    # warnings): 0.4 ms a time on a course shader, 2 ms of a 40 ms verdict.
    return _LINE_DIRECTIVE.sub("", _asciify_comments(text))


def decode_shader(data: bytes, *, max_bytes: int) -> ShaderSource:
    """Decode uploaded bytes or raise `RejectedSource` with a message for the student."""
    if len(data) > max_bytes:
        raise RejectedSource(
            Text(
                f"The file is {len(data)} bytes; the limit is {max_bytes} bytes. "
                "Upload only your vertex shader source.",
                f"ファイルが {len(data)} バイトあります。上限は {max_bytes} バイトです。"
                "頂点シェーダのソースだけをアップロードしてください。",
            )
        )
    warnings: list[Text] = []
    if data.startswith(_BOM):
        data = data[len(_BOM) :]
        warnings.append(
            Text(
                "The file starts with a UTF-8 byte-order mark (BOM). Mesa's compiler rejects it "
                "with 'unexpected HASH_TOKEN' at line 1; it was removed for grading. "
                "Save the file as UTF-8 without BOM.",
                "ファイルの先頭に UTF-8 の BOM があります。Mesa のコンパイラは 1 行目で "
                "'unexpected HASH_TOKEN' として拒否するため、採点では取り除きました。"
                "BOM なしの UTF-8 で保存してください。",
                line=1,
            )
        )
    if b"\x00" in data:
        raise RejectedSource(
            Text(
                "The file contains NUL bytes: it is not a text file. Upload the .vert source file.",
                "ファイルに NUL バイトが含まれています。テキストファイルではありません。"
                ".vert のソースファイルをアップロードしてください。",
            )
        )
    text, encoding = _decode_text(data)
    text = text.replace("\r\n", "\n").replace("\r", "\n")
    bad = _first_control_character(text)
    if bad is not None:
        line, char = bad
        raise RejectedSource(
            Text(
                f"Line {line} contains the control character U+{ord(char):04X}: "
                "this does not look like a text file.",
                f"{line} 行目に制御文字 U+{ord(char):04X} があります。テキストファイルではないようです。",
                line=line,
            )
        )
    if not text.strip():
        raise RejectedSource(
            Text(
                "The file is empty. Upload your ggsample10.vert with its source code.",
                "ファイルが空です。ソースコードの入った ggsample10.vert をアップロードしてください。",
            )
        )
    warnings += _line_directive_warnings(text)
    return ShaderSource(text=text, encoding=encoding, warnings=tuple(warnings))


_LINE_DIRECTIVE = re.compile(r"^[ \t]*#[ \t]*line\b[^\n]*$", re.MULTILINE)


def _line_directive_warnings(text: str) -> list[Text]:
    """A `#line` directive is ignored when grading; the first one is pointed out."""
    match = _LINE_DIRECTIVE.search(text)
    if match is None:
        return []
    line = text.count("\n", 0, match.start()) + 1
    return [
        Text(
            f"Line {line}: '#line' renumbers the compiler's messages; the grader ignores it, so "
            "that every message names a line of your file. Remove it.",
            f"{line} 行目: '#line' はコンパイラのメッセージの行番号を変えます。採点では無視し、"
            "メッセージがファイルの行を指すようにしています。削除してください。",
            line=line,
        )
    ]


def _decode_text(data: bytes) -> tuple[str, str]:
    for encoding in ("utf-8", "cp932"):
        try:
            return data.decode(encoding), encoding
        except UnicodeDecodeError:
            continue
    raise RejectedSource(
        Text(
            "The file is neither UTF-8 nor Shift_JIS text. Save it as UTF-8 and upload again.",
            "ファイルが UTF-8 でも Shift_JIS でもありません。UTF-8 で保存してアップロードし直してください。",
        )
    )


def _first_control_character(text: str) -> tuple[int, str] | None:
    for number, line in enumerate(text.split("\n"), start=1):
        for char in line:
            if (ord(char) < 0x20 or ord(char) == 0x7F) and char not in _ALLOWED_CONTROLS:
                return number, char
    return None


def _asciify_comments(text: str) -> str:
    out: list[str] = []
    i, n = 0, len(text)
    in_line = in_block = False
    while i < n:
        c = text[i]
        nxt = text[i + 1] if i + 1 < n else ""
        if in_line:
            if c == "\n":
                in_line = False
            out.append(c if c.isascii() else " ")
        elif in_block:
            if c == "*" and nxt == "/":
                in_block = False
                out.append("*/")
                i += 2
                continue
            out.append(c if c.isascii() else " ")
        elif c == "/" and nxt == "/":
            in_line = True
            out.append("//")
            i += 2
            continue
        elif c == "/" and nxt == "*":
            in_block = True
            out.append("/*")
            i += 2
            continue
        else:
            out.append(c)
        i += 1
    return "".join(out)


def non_ascii_outside_comments(text: str) -> list[tuple[int, str]]:
    """(line, character) of each non-ASCII character in code, e.g. a full-width space."""
    cleaned = _asciify_comments(text)
    found: list[tuple[int, str]] = []
    for number, line in enumerate(cleaned.split("\n"), start=1):
        found.extend((number, char) for char in line if not char.isascii())
    return found
