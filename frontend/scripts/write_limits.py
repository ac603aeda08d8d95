"""Write src/api/limits.ts (the maxLength of every string property of the request and response schemas)
from src/client/openapi.json: ``python3 scripts/write_limits.py`` after ``make client``."""

from __future__ import annotations

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent.parent
HEAD = """/**
 * The server's length limits of the text fields (``maxLength`` of the request schemas), copied from the
 * generated OpenAPI document so the forms can give their inputs ``maxLength`` without bundling the
 * 1 MB document. ``limits.test.ts`` fails when it no longer matches ``client/openapi.json`` (after
 * ``make client``): regenerate it with ``python3 scripts/write_limits.py``.
 */
export const MAX_LENGTH = {"""
TAIL = """} as const satisfies Record<string, Record<string, number>>;

export type LimitedSchema = keyof typeof MAX_LENGTH;

/** The server's ``maxLength`` of ``field`` in ``schema`` (undefined when it has none). */
export function maxLengthOf<S extends LimitedSchema>(schema: S, field: keyof (typeof MAX_LENGTH)[S]): number {
  return MAX_LENGTH[schema][field] as number;
}
"""


def _max_length(prop: dict) -> int | None:
    if "maxLength" in prop:
        return int(prop["maxLength"])
    for alt in prop.get("anyOf", []):
        if "maxLength" in alt:
            return int(alt["maxLength"])
    return None


def main() -> None:
    spec = json.loads((HERE / "src/client/openapi.json").read_text())
    lines = [HEAD]
    for name, schema in sorted(spec["components"]["schemas"].items()):
        fields = {
            f: m for f, p in sorted((schema.get("properties") or {}).items()) if (m := _max_length(p)) is not None
        }
        if fields:
            inner = ", ".join(f"{k}: {v}" if k.isidentifier() else f"{json.dumps(k)}: {v}" for k, v in fields.items())
            lines.append(f"  {name}: {{ {inner} }},")
    (HERE / "src/api/limits.ts").write_text("\n".join(lines) + "\n" + TAIL)


if __name__ == "__main__":
    main()
