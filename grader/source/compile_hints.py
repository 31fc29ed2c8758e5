"""What a compiler's message means, in English and Japanese, and what to do.

Mesa's messages are English and terse.  `explain` recognises the errors a beginner
meets (measured: each pattern below is the text this Mesa prints for a mistake of that
class, tests/grader/test_compile_hints.py compiles one of each) and gives the message
in Japanese (Mesa's own words stay in the compiler output the page shows below it, to
be searched), with a hint.
`header_advice` and `portability_warnings` read the `#version` line: a missing one,
an OpenGL ES / WebGL header, a version the fixed fragment shader does not share, and
what macOS's OpenGL 4.1 core profile rejects although Mesa accepts it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from grader.text import Text


@dataclass(frozen=True)
class Explanation:
    # Compiled by the first `explain` (re's cache keeps them), not at import: the thirty
    # patterns were 1.6 ms of `import grader.engine`, and only a compiler message needs them.
    pattern: str
    translation: str  # Mesa's (English) message in Japanese; {1}, {2} are the pattern's groups
    hint: Text


def _e(pattern: str, translation: str, hint: Text | None = None) -> Explanation:
    return Explanation(pattern, translation, hint or Text("", ""))


_Q = r"[`'\"]"  # Mesa quotes names as `name' or 'name'
EXPLANATIONS: tuple[Explanation, ...] = (
    _e(
        r"syntax error, unexpected end of file",
        "構文エラー: 文の途中でファイルが終わっています",
        Text(
            "The file ends inside a statement: look for a missing ';' or '}'.",
            "';' や '}' の抜けを確認してください。",
        ),
    ),
    _e(
        r"syntax error, unexpected NEW_IDENTIFIER",
        "構文エラー: ここに知らない名前があります",
        Text(
            "The compiler met a name it does not know where a type or keyword belongs: a type "
            "from HLSL (float3, half) or a missing ';' on the line before.",
            "型やキーワードがあるべき所に知らない名前があります。HLSL の型 (float3, half) や、"
            "前の行の ';' の抜けを確認してください。",
        ),
    ),
    _e(
        r"syntax error, unexpected (\S+?),? expecting (.+)",
        "構文エラー: 予期しない {1} です（{2} が必要）",
        Text(
            "Often the line before is unfinished: a missing ';' or ')'.",
            "前の行が終わっていないことがよくあります。';' や ')' の抜けを確認してください。",
        ),
    ),
    _e(
        r"syntax error, unexpected (\S+)",
        "構文エラー: 予期しない {1} です",
        Text(
            "Check this line and the one before for a missing ';', ')' or an operator GLSL does not have "
            "(** is not a power: use pow or x * x).",
            "この行と前の行で ';' や ')' の抜け、GLSL にない演算子 (** はべき乗ではありません。pow か x * x) "
            "を確認してください。",
        ),
    ),
    _e(
        rf"{_Q}(\w+)'? used uninitialized",
        "「{1}」に値を入れる前に使っています",
        Text(
            "GLSL leaves its value undefined until then: the grader's driver used one value, a GPU "
            "may use another. Give it a value before the first use (the expected shader starts "
            "from the formula).",
            "それまでの値は GLSL では未定義です（採点のドライバと GPU で違う値になり得ます）。"
            "最初に使う前に値を入れてください。",
        ),
    ),
    _e(
        rf"{_Q}(\w+)'? undeclared",
        "「{1}」が宣言されていません",
        Text(
            "Declare it before using it (a name is known only after its declaration, in its block).",
            "使う前に宣言してください（名前は宣言の後、そのブロックの中でだけ使えます）。",
        ),
    ),
    _e(
        rf"LHS of {_Q}\^' must be an integer",
        "'^' の左辺は整数でなければなりません",
        Text(
            "In GLSL '^' is the bitwise XOR of integers, not a power: write x * x.",
            "GLSL の '^' は整数の排他的論理和で、べき乗ではありません。x * x と書いてください。",
        ),
    ),
    _e(
        r"(?:initializer|value) of type (\w+) cannot be assigned to variable of type (\w+)",
        "型 {1} の値は型 {2} の変数に代入できません",
        Text(
            "The two sides have different types: take .xyz of a vec4 for a vec3, "
            "write 1.0 (not 1) for a float.",
            "両辺の型が違います。vec4 から vec3 には .xyz を取り、"
            "float には 1 ではなく 1.0 と書いてください。",
        ),
    ),
    _e(
        r"no matching function for call to `([^']*)'",
        "呼び出し {1} に合う関数がありません",
        Text(
            "The arguments' types fit no version of this function: e.g. dot needs two vectors of the same "
            "size, pow two floats.",
            "引数の型に合う関数がありません。例えば dot は同じ大きさのベクトル 2 つ、"
            "pow は float 2 つを取ります。",
        ),
    ),
    _e(
        rf"no function with name {_Q}(\w+)'",
        "「{1}」という名前の関数はありません",
        Text(
            "GLSL has no such function (saturate, mul, lerp, frac are HLSL: use clamp(x, 0.0, 1.0), *, mix, "
            "fract), or it is declared after its use.",
            "GLSL にこの関数はありません（saturate, mul, lerp, frac は HLSL です。clamp(x, 0.0, 1.0), *, "
            "mix, fract を使います）。または使う場所より後で宣言されています。",
        ),
    ),
    _e(
        r"invalid swizzle / mask `(\w+)'",
        "成分の指定「{1}」が無効です",
        Text(
            "A vec3 has only .x .y .z (or .r .g .b); a float has no components.",
            "vec3 の成分は .x .y .z（または .r .g .b）だけです。float には成分がありません。",
        ),
    ),
    _e(
        r"cannot access field `(\w+)' of non-structure / non-vector",
        "ベクトルでない値から成分「{1}」は取り出せません",
        Text("This value is a float, not a vector.", "この値は float で、ベクトルではありません。"),
    ),
    _e(
        rf"assignment to read-only variable {_Q}(\w+)'",
        "読み取り専用の変数「{1}」に代入しています",
        Text(
            "Inputs (pv, nv), uniforms (mg, sh) and constants cannot be written: copy the value into a "
            "local variable first.",
            "入力 (pv, nv)、uniform (mg, sh)、定数には代入できません。まずローカル変数にコピーしてください。",
        ),
    ),
    _e(
        r"array index must be < (\d+)",
        "配列の添字は {1} 未満でなければなりません",
        Text("The coefficients are sh[0] to sh[8].", "係数は sh[0] から sh[8] です。"),
    ),
    _e(
        r"`(\w+)' redeclared",
        "「{1}」が二重に宣言されています",
        Text(
            "Give the second one another name, or assign to the first without repeating its type.",
            "2 つ目に別の名前を付けるか、型を書かずに 1 つ目へ代入してください。",
        ),
    ),
    _e(
        r"too few components to construct `(\w+)'",
        "{1} を作るには成分が足りません",
        Text("A vec3 needs three values (or one, repeated).", "vec3 には値が 3 つ（または 1 つ）必要です。"),
    ),
    _e(
        r"too many parameters to `(\w+)' constructor",
        "{1} のコンストラクタの引数が多すぎます",
        Text(
            "A vec3 takes three values; take .xyz of a vec4.",
            "vec3 の値は 3 つです。vec4 からは .xyz を取ってください。",
        ),
    ),
    _e(
        r"illegal use of reserved word `(\w+)'",
        "予約語「{1}」は名前に使えません",
        Text(
            "GLSL reserves it (input, output, sample, half, filter, ...): rename the variable.",
            "GLSL の予約語です（input, output, sample, half, filter など）。変数名を変えてください。",
        ),
    ),
    _e(
        r"vector size mismatch for arithmetic operator",
        "演算子の両辺のベクトルの大きさが違います",
        Text(
            "E.g. vec3 + vec4: take .xyz of the vec4.",
            "例えば vec3 + vec4 です。vec4 の .xyz を取ってください。",
        ),
    ),
    _e(
        r"size mismatch for matrix multiplication",
        "行列とベクトルの大きさが合いません",
        Text(
            "A mat4 multiplies a vec4: write (mg * nv).xyz, not mg * n with a vec3.",
            "mat4 には vec4 を掛けます。vec3 の n ではなく (mg * nv).xyz と書いてください。",
        ),
    ),
    _e(
        r"could not implicitly convert operands to arithmetic operator",
        "演算子のオペランドを暗黙に変換できません",
        Text(
            "Mixing int and float: write 2.0 instead of 2.",
            "int と float が混ざっています。2 ではなく 2.0 と書いてください。",
        ),
    ),
    _e(
        r"GLSL ([\d.]+(?: ES)?) is not supported",
        "GLSL {1} はサポートされていません",
        Text(
            "Keep the template's '#version 410 core'.",
            "テンプレートの '#version 410 core' のままにしてください。",
        ),
    ),
    _e(
        r"#version must appear on the first line",
        "#version は最初の行に書かなければなりません",
        Text(
            "Move '#version 410 core' to line 1; only comments and blank lines may come before it.",
            "'#version 410 core' を 1 行目に移してください。前に書けるのはコメントと空行だけです。",
        ),
    ),
    _e(
        r"function `(\w+)' has non-void return type (\w+), but no return statement",
        "関数「{1}」は {2} を返すはずですが return 文がありません",
        Text("End the function with 'return value;'.", "関数の最後に 'return 値;' を書いてください。"),
    ),
    _e(
        r"`return' with wrong type (\w+), in function `(\w+)' returning (\w+)",
        "関数「{2}」は {3} を返しますが、return の値の型は {1} です",
        Text(
            "main returns nothing: write the result to idiff.",
            "main は何も返しません。結果は idiff に書いてください。",
        ),
    ),
    _e(
        r"if-statement condition must be scalar boolean",
        "if 文の条件はスカラーの bool でなければなりません",
        Text(
            "Compare one component (e.x > 0.0) or use any()/all().",
            "1 つの成分を比べるか (e.x > 0.0)、any()/all() を使ってください。",
        ),
    ),
    _e(
        r"operands to relational operators must be scalar and numeric",
        "比較演算子の両辺はスカラーの数値でなければなりません",
        Text(
            "Vectors are compared with lessThan()/greaterThan(), or component by component.",
            "ベクトルは lessThan()/greaterThan() か成分ごとに比べます。",
        ),
    ),
    _e(
        r"C-style initialization requires",
        "{...} による初期化はこの版の GLSL では使えません",
        Text(
            "Write float w[3] = float[3](1.0, 2.0, 3.0);",
            "float w[3] = float[3](1.0, 2.0, 3.0); と書いてください。",
        ),
    ),
    _e(
        r"initializer of const variable `(\w+)' must be a constant expression",
        "const 変数「{1}」の初期値は定数式でなければなりません",
        Text(
            "A value computed from the normal is not constant: drop 'const'.",
            "法線から計算する値は定数ではありません。'const' を外してください。",
        ),
    ),
    _e(
        r"array size must be a constant valued expression",
        "配列の大きさは定数式でなければなりません",
        Text(
            "Write the size as a literal or a const int.", "大きさはリテラルか const int で書いてください。"
        ),
    ),
    _e(
        r"unrecognized layout identifier `(\w+)'",
        "layout の指定「{1}」がわかりません",
        Text(
            "Keep the template's 'layout (location = 0) in vec4 pv;'.",
            "テンプレートの 'layout (location = 0) in vec4 pv;' のままにしてください。",
        ),
    ),
)


def explain(text: str) -> tuple[str, Text] | None:
    """(Mesa's message in Japanese, the hint), or None."""
    for explanation in EXPLANATIONS:
        match = re.search(explanation.pattern, text)
        if match:
            groups = {f"{{{i}}}": g or "" for i, g in enumerate(match.groups(), start=1)}
            translation = explanation.translation
            for key, value in groups.items():
                translation = translation.replace(key, value)
            return translation, explanation.hint
    return None


_VERSION = re.compile(r"^[ \t]*#[ \t]*version[ \t]+(\d+)(?:[ \t]+(\w+))?", re.MULTILINE)
MACOS_MIN_VERSION, MACOS_MAX_VERSION = 150, 410  # Apple's core profile: GLSL 1.50 to 4.10


@dataclass(frozen=True)
class VersionLine:
    number: int | None  # None: no #version line (GLSL 1.10)
    profile: str  # "core", "es", "compatibility" or ""
    line: int | None

    @property
    def es(self) -> bool:
        return self.profile == "es" or self.number == 100


def version_line(text: str) -> VersionLine:
    match = _VERSION.search(text)
    if match is None:
        return VersionLine(None, "", None)
    return VersionLine(int(match.group(1)), match.group(2) or "", text[: match.start()].count("\n") + 1)


def header_advice(text: str, fixed_version: int = 410) -> Text | None:
    """Why a shader with this header fails to compile or link, and what to write."""
    version = version_line(text)
    keep = f"#version {fixed_version} core"
    if version.number is None:
        return Text(
            f"The file has no '#version' line, so the compiler reads it as GLSL 1.10, which has no "
            f"'layout', 'in' or 'out': that is what the errors below say. Put '{keep}' on the first line.",
            f"'#version' の行がないため、コンパイラは GLSL 1.10 として読みます。1.10 には 'layout'、"
            f"'in'、'out' がありません。下のエラーはそのためです。1 行目に '{keep}' と書いてください。",
        )
    if version.es:
        header = f"#version {version.number}{' es' if version.profile == 'es' else ''}"
        return Text(
            f"Line {version.line}: '{header}' is OpenGL ES / WebGL GLSL; the course program and its fixed "
            f"fragment shader use desktop OpenGL, and the two kinds cannot be linked together. Write "
            f"'{keep}' (a 'precision' line may stay: desktop GLSL ignores it).",
            f"{version.line} 行目: '{header}' は OpenGL ES / WebGL の GLSL です。授業のプログラムと固定の"
            f"フラグメントシェーダはデスクトップの OpenGL を使うので、一緒にリンクできません。'{keep}' と"
            "書いてください（'precision' の行は残してもかまいません）。",
            line=version.line,
        )
    if version.number != fixed_version and not MACOS_MIN_VERSION <= version.number <= 450:
        return Text(
            f"Line {version.line}: your shader declares #version {version.number}, the fixed fragment "
            f"shader #version {fixed_version} core; features of the template (layout, in, out) need the "
            f"template's version. Keep '{keep}'.",
            f"{version.line} 行目: あなたのシェーダは #version {version.number}、"
            f"固定のフラグメントシェーダは #version {fixed_version} core です。"
            "テンプレートの機能 (layout, in, out) にはテンプレートの"
            f"版が必要です。'{keep}' のままにしてください。",
            line=version.line,
        )
    return None


# Compatibility-profile names Mesa accepts in a core shader's compile (or in old
# versions) but macOS's core profile rejects.
_REMOVED = re.compile(
    r"(?<![\w.])(attribute|varying|gl_FragColor|gl_FragData|texture2D|textureCube|gl_ModelViewMatrix|"
    r"gl_ModelViewProjectionMatrix|gl_NormalMatrix|gl_Normal|gl_Vertex|ftransform)\b"
)
_COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/", re.DOTALL)


def portability_warnings(text: str) -> list[Text]:
    """What compiles here but not under macOS's OpenGL 4.1 core profile."""
    found: list[Text] = []
    version = version_line(text)
    keep = Text("Keep '#version 410 core'.", "'#version 410 core' のままにしてください。")
    if version.number is None:
        found.append(Text(
            "The file has no '#version' line: it is GLSL 1.10, which macOS's core profile (GLSL 1.50 "
            f"to 4.10) does not compile. {keep.en}",
            f"'#version' の行がありません。GLSL 1.10 になり、macOS のコアプロファイル (GLSL 1.50〜4.10) "
            f"ではコンパイルできません。{keep.ja}",
        ))  # fmt: skip
    elif not version.es and not MACOS_MIN_VERSION <= version.number <= MACOS_MAX_VERSION:
        found.append(Text(
            f"Line {version.line}: #version {version.number} is accepted here, but macOS's core profile "
            f"compiles only #version 150 to 410: the course program would not run there. {keep.en}",
            f"{version.line} 行目: #version {version.number} はここでは通りますが、"
            f"macOS のコアプロファイルは #version 150〜410 だけです。授業のプログラムが動きません。{keep.ja}",
            line=version.line,
        ))  # fmt: skip
    code = _COMMENT.sub(lambda m: "\n" * m.group(0).count("\n"), text)
    seen: set[str] = set()
    for number, row in enumerate(code.split("\n"), start=1):
        for match in _REMOVED.finditer(row):
            word = match.group(1)
            if word in seen:
                continue
            seen.add(word)
            found.append(_removed_word(word, number))
    return found


def _removed_word(word: str, line: int) -> Text:
    instead = {
        "attribute": Text("'layout (location = N) in'", "'layout (location = N) in'"),
        "varying": Text("'out'", "'out'"),
        "gl_FragColor": Text("an 'out vec4' of the fragment shader", "フラグメントシェーダの 'out vec4'"),
        "gl_FragData": Text("'out vec4' outputs", "'out vec4' の出力"),
        "texture2D": Text("texture()", "texture()"),
        "textureCube": Text("texture()", "texture()"),
    }.get(word, Text("the template's uniforms (mw, mc, mg) and inputs (pv, nv)",
                     "テンプレートの uniform (mw, mc, mg) と入力 (pv, nv)"))  # fmt: skip
    return Text(
        f"Line {line}: '{word}' belongs to old or compatibility GLSL; Mesa accepts it here, but macOS's "
        f"core profile rejects it. Use {instead.en}.",
        f"{line} 行目: '{word}' は古い GLSL（互換プロファイル）のものです。ここでは通りますが、macOS の"
        f"コアプロファイルでは拒否されます。代わりに {instead.ja} を使ってください。",
        line=line,
    )


# Mesa's words where a statement was left open: the token after it is unexpected.
_EXPECTING_END = re.compile(r"syntax error, unexpected (\S+?),? expecting .*';'")
# What the unexpected token is, by the start of the line it must begin (Mesa's columns are
# not the token's: "line 29, column 8" for a `k2` at column 15, so the text decides).
_LINE_STARTS = {
    "CONST_TOK": r"const\b",
    "BASIC_TYPE_TOK": r"(?:float|int|uint|bool|double|[ibud]?vec[234]|d?mat[234](?:x[234])?)\b",
    "IDENTIFIER": r"[A-Za-z_]\w*",
    "NEW_IDENTIFIER": r"[A-Za-z_]\w*",
    "UNIFORM": r"uniform\b",
    "OUT": r"out\b",
    "IN": r"in\b",
    "LAYOUT_TOK": r"layout\b",
    "RETURN": r"return\b",
    "FOR": r"for\b",
    "IF": r"if\b",
}


def unfinished_above(text: str, line: int | None, lines: list[str]) -> int | None:
    """The line a missing ';' belongs to, where Mesa reports the next line's first token
    (`const float c3 = 0.743125` then `const float c4`: "line 20, unexpected CONST_TOK,
    expecting ',' or ';'"); None where that token does not begin its line, or the code
    line above ends a statement, opens or closes a block, or is a directive."""
    found = _EXPECTING_END.search(text)
    if line is None or found is None or found.group(1) not in _LINE_STARTS:
        return None
    if not re.match(_LINE_STARTS[found.group(1)], lines[line - 1].lstrip()):
        return None
    for number in range(line - 1, 0, -1):
        code = lines[number - 1].split("//")[0].strip()
        if not code:
            continue
        if code.endswith((";", "{", "}", ",")) or code.startswith("#") or code.endswith("*/"):
            return None
        return number
    return None
