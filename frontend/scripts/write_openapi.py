"""Write the backend's OpenAPI document, the input of the generated TypeScript client.

    .venv/bin/python frontend/scripts/write_openapi.py frontend/src/client/openapi.json

`make client` runs this and then `openapi-typescript` (src/client/schema.d.ts); both files are committed
and never edited by hand. tests/test_openapi_client.py fails when they are out of date.
"""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path
from typing import Any


def openapi_document() -> dict[str, Any]:
    """The OpenAPI document of an app built with throw-away settings (nothing of var/ is touched)."""
    from dmhub.core.config import Settings
    from dmhub.main import create_app

    with tempfile.TemporaryDirectory(prefix="dmhub-openapi-") as tmp:
        settings = Settings(var_dir=Path(tmp), environment="test", frontend_dist=Path(tmp) / "dist")
        app = create_app(settings)
        document = app.openapi()
        app.state.db.dispose()
    return document


def render_openapi() -> str:
    return json.dumps(openapi_document(), indent=2, ensure_ascii=False) + "\n"


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    out = Path(argv[1])
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(render_openapi(), encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv))
