"""`python -m app [--host 127.0.0.1] [--port 8000]`: serve with uvicorn."""

from __future__ import annotations

import argparse
import sys

import uvicorn
from pydantic import ValidationError

from app.core.config import Settings, get_settings
from app.http.server import uvicorn_options


def main() -> None:
    parser = argparse.ArgumentParser(prog="python -m app", description="Serve the shader grader.")
    parser.add_argument("--host", default="127.0.0.1", help="address to listen on (0.0.0.0 for all)")
    parser.add_argument("--port", type=int, default=8000)
    parser.add_argument("--log-level", default="info")
    args = parser.parse_args()
    settings = settings_or_exit()
    uvicorn.run(
        "app.main:create_app",
        factory=True,
        host=args.host,
        port=args.port,
        log_level=args.log_level,
        **uvicorn_options(settings),
    )


def settings_or_exit() -> Settings:
    """The settings, or the reasons they are refused (a weak secret...) and exit status 2."""
    try:
        return get_settings()
    except ValidationError as exc:
        for error in exc.errors():
            where = ".".join(str(part) for part in error["loc"]) or "settings"
            print(f"grader: refusing to start: {where}: {error['msg']}", file=sys.stderr)
        sys.exit(2)


if __name__ == "__main__":
    main()
