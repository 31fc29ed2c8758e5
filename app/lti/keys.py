"""The tool's RSA key pair: made at the first start, kept in the data dir (0600, like the
instructor token), published as a JWKS at /lti/jwks.  Platforms check the tool's signed
requests (the token request of grade and roster calls, deep-linking answers) with it."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cryptography.hazmat.primitives import serialization
from cryptography.hazmat.primitives.asymmetric import rsa
from pylti1p3.registration import Registration

from app.core.security import ensure_secret

KEY_FILE = "lti-private-key.pem"


def _new_private_pem() -> str:
    key = rsa.generate_private_key(public_exponent=65537, key_size=2048)
    return key.private_bytes(
        serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8, serialization.NoEncryption()
    ).decode("ascii")


@dataclass(frozen=True)
class ToolKeys:
    private_pem: str
    public_pem: str

    def jwk(self) -> dict[str, Any]:
        """The public key as a JWK: RS256, for signatures, its kid the key's thumbprint
        (pylti1p3 signs with that kid, so the platform finds this key by it)."""
        return dict(Registration.get_jwk(self.public_pem))

    def jwks(self) -> dict[str, list[dict[str, Any]]]:
        return {"keys": [self.jwk()]}


def ensure_tool_keys(data_dir: Path) -> ToolKeys:
    """The key pair kept in `data_dir`, made now if there is none (several processes
    starting at once agree on one: app.core.security.ensure_secret)."""
    pem, _made = ensure_secret(None, data_dir, KEY_FILE, _new_private_pem)
    private = serialization.load_pem_private_key(pem.encode("ascii"), password=None)
    public = private.public_key().public_bytes(
        serialization.Encoding.PEM, serialization.PublicFormat.SubjectPublicKeyInfo
    )
    return ToolKeys(private_pem=pem + "\n", public_pem=public.decode("ascii"))
