"""Alembic's environment: the service's own models, the connection the app hands in.

The app runs `upgrade head` at start (`app.storage.database.migrate`) with a connection
of its own in `config.attributes["connection"]`.  From the command line (new revisions,
`upgrade --sql`), the URL comes from `-x url=...` or the service's settings.
"""

from __future__ import annotations

from alembic import context
from sqlalchemy import Connection, create_engine

from app.storage.models import Base

config = context.config


def _url() -> str:
    given = context.get_x_argument(as_dictionary=True).get("url") or config.get_main_option("sqlalchemy.url")
    if given:
        return given
    from app.core.config import get_settings

    return get_settings().sqlalchemy_url


def _run(connection: Connection) -> None:
    context.configure(
        connection=connection,
        target_metadata=Base.metadata,
        render_as_batch=connection.dialect.name == "sqlite",  # SQLite alters tables by copying them
        compare_type=True,
    )
    with context.begin_transaction():
        context.run_migrations()


if context.is_offline_mode():
    context.configure(url=_url(), target_metadata=Base.metadata, literal_binds=True)
    with context.begin_transaction():
        context.run_migrations()
else:
    shared = config.attributes.get("connection")
    if shared is not None:
        _run(shared)
    else:
        engine = create_engine(_url())
        with engine.connect() as connection:
            _run(connection)
            connection.commit()
        engine.dispose()
