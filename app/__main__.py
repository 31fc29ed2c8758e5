"""`python -m app [--host 127.0.0.1] [--port 8000]`: serve with uvicorn."""

from __future__ import annotations

import argparse

import uvicorn

from app.core.config import get_settings
from app.core.server import uvicorn_options


def main() -> None:
    parser = argparse.ArgumentParser(prog="python -m app", description="Serve the shader grader.")
    parser.add_argument("--host", default="127.0.0.1", help="address to listen on (0.0.0.0 for all)")
    parser.add_argument("--port", type=int, default=8000)
    parser.add_argument("--log-level", default="info")
    args = parser.parse_args()
    uvicorn.run(
        "app.main:create_app",
        factory=True,
        host=args.host,
        port=args.port,
        log_level=args.log_level,
        **uvicorn_options(get_settings()),
    )


if __name__ == "__main__":
    main()
