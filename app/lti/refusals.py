"""Why a login or launch was refused, in the reader's words (Japanese and English).

pylti1p3 raises with an English sentence of its own; `refusal_of` turns each into one of
the reasons below, which the refusal page shows with what to do.  The reasons follow the
checks of the LTI security framework: the platform and its deployment are registered,
the token is signed by the platform's key, meant for this tool (aud), not expired, its
nonce not used before, and the state is the one this browser was given at login.
"""

from __future__ import annotations

from dataclasses import dataclass

from grader import Text

_ASK = Text(
    "Open the activity again from the course page; if this happens again, tell your instructor.",
    "コースのページから活動をもう一度開いてください。繰り返す場合は教員に知らせてください。",
)
_ADMIN = Text(
    "The site administrator registers the platform with the grader (docs/lti.md).",
    "サイト管理者が採点サービスにプラットフォームを登録する必要があります（docs/lti.md）。",
)


@dataclass(frozen=True)
class Refusal(Exception):
    code: str
    text: Text
    advice: Text = _ASK
    status: int = 400


REASONS: dict[str, Refusal] = {
    r.code: r
    for r in (
        Refusal(
            "unknown_platform",
            Text("This learning platform is not registered with the grader.",
                 "この学習プラットフォームは採点サービスに登録されていません。"),
            _ADMIN,
            403,
        ),
        Refusal(
            "unknown_deployment",
            Text("This deployment of the tool is not registered with the grader.",
                 "このツールのデプロイメントは採点サービスに登録されていません。"),
            _ADMIN,
            403,
        ),
        Refusal(
            "wrong_audience",
            Text("The launch was meant for another tool (its audience is not this tool's client id).",
                 "この起動は別のツール宛てです（audience がこのツールのクライアント ID ではありません）。"),
            _ADMIN,
            403,
        ),
        Refusal(
            "bad_signature",
            Text("The launch's signature does not match the platform's key.",
                 "起動データの署名がプラットフォームの鍵と一致しません。"),
            status=403,
        ),
        Refusal(
            "expired",
            Text("The launch has expired.", "起動データの有効期限が切れています。"),
        ),
        Refusal(
            "replayed",
            Text("This launch was already used once (its nonce is not new).",
                 "この起動データはすでに一度使われています（nonce が新しくありません）。"),
        ),
        Refusal(
            "bad_state",
            Text("The launch does not belong to the login this browser started (state).",
                 "この起動は、このブラウザが始めたログインのものではありません（state）。"),
            Text("Open the activity again from the course page. If it happens every time inside the "
                 "course page, this browser blocks the cookie the launch needs there: ask for the "
                 "activity to open in a new window (Moodle: Default launch container, New window).",
                 "コースのページから活動をもう一度開いてください。コースのページの中で毎回こうなる場合は、"
                 "このブラウザが起動に必要な cookie をそこでは拒んでいます。活動を新しいウィンドウで開く"
                 "設定にするよう頼んでください（Moodle: Default launch container を New window に）。"),
        ),
        Refusal(
            "bad_login",
            Text("The login request is missing the issuer or the login hint.",
                 "ログイン要求に issuer または login_hint がありません。"),
        ),
        Refusal(
            "bad_token",
            Text("The launch carries no readable id_token.",
                 "起動データに読み取れる id_token がありません。"),
        ),
        Refusal(
            "bad_message",
            Text("The launch is not one the grader takes (a resource link or deep linking request).",
                 "採点サービスが受け付ける起動（リソースリンクかディープリンク）ではありません。"),
        ),
        Refusal(
            "platform_unreachable",
            Text("The platform's public keys could not be fetched.",
                 "プラットフォームの公開鍵を取得できませんでした。"),
            status=502,
        ),
        Refusal(
            "not_staff",
            Text("Only an instructor can add the grader's activity to a course.",
                 "採点サービスの活動をコースに追加できるのは教員だけです。"),
            status=403,
        ),
        Refusal(
            "registration_denied",
            Text("This registration URL is not the grader's (its secret is wrong or old).",
                 "この登録 URL は採点サービスのものではありません（秘密の部分が違うか古いものです）。"),
            Text("Copy the URL again from GET /api/lti/registration-url (docs/lti.md).",
                 "GET /api/lti/registration-url から URL をもう一度コピーしてください（docs/lti.md）。"),
            403,
        ),
        Refusal(
            "ticket_expired",
            Text("This page's launch has expired.", "このページの起動の有効期限が切れています。"),
            status=403,
        ),
    )
}  # fmt: skip

# pylti1p3's sentences, by the words that say which check failed (first match wins).
_SAID = (
    ("Could not find registration", "unknown_platform"),
    ("Registration not found", "unknown_platform"),
    ("Client id not registered", "wrong_audience"),
    ("Unable to find deployment", "unknown_deployment"),
    ("deployment_id is not set", "unknown_deployment"),
    ("Signature has expired", "expired"),
    ("Invalid audience", "wrong_audience"),
    ("Unable to find public key", "bad_signature"),
    ("Can't decode id_token", "bad_signature"),
    ("Error during fetch URL", "platform_unreachable"),
    ("Invalid response from", "platform_unreachable"),
    ("Invalid Nonce", "replayed"),
    ('"nonce" is empty', "replayed"),
    ("State not found", "bad_state"),
    ("Missing state", "bad_state"),
    ("Could not find issuer", "bad_login"),
    ("Could not find login hint", "bad_login"),
    ("Missing id_token", "bad_token"),
    ("Invalid id_token", "bad_token"),
    ("Invalid JWT format", "bad_token"),
)


def refusal_of(error: Exception) -> Refusal:
    if isinstance(error, Refusal):
        return error
    said = str(error)
    for words, code in _SAID:
        if words in said:
            return REASONS[code]
    return REASONS["bad_message"]
