"""A sweep's results as data: one flat row per case (CSV), one JSON object per case
(JSON Lines), and a figure straight from the rows.

A row holds ``case`` (the index), the case's fields as the spec gave them (nested ones
dotted: ``attack.gamma``), ``status`` (ok or error), ``error``, ``seconds`` and the
result flattened the same way; where the result restates an input (``alpha``), its
normalized exact value replaces the input's spelling.  An exact rational ``{"exact": "7/10", "value": 0.7}``
becomes two columns, ``efficiency`` = ``7/10`` and ``efficiency_float`` = ``0.7``; lists
are written as JSON.
"""

from __future__ import annotations

import csv
import io
import json
from fractions import Fraction

from ..errors import InvalidInput

__all__ = ["flat_row", "rows_csv", "rows_jsonl", "json_record", "plot_rows", "without_timings"]

_ROW_HEAD = ("case", "status", "error", "seconds")


def _flatten(prefix: str, value, out: dict) -> None:
    if isinstance(value, dict) and set(value) == {"exact", "value"}:
        out[prefix] = value["exact"]
        out[f"{prefix}_float"] = value["value"]
    elif isinstance(value, dict):
        for key, item in value.items():
            _flatten(f"{prefix}.{key}" if prefix else key, item, out)
    elif isinstance(value, (list, tuple)):
        out[prefix] = json.dumps(value, separators=(",", ":"))
    else:
        out[prefix] = value


def flat_row(index: int, body: dict, ok: bool, result: dict | None, error: str, seconds: float) -> dict:
    """The CSV row of one case (see the module's docstring)."""
    row = {"case": index, "status": "ok" if ok else "error", "error": error, "seconds": round(seconds, 6)}
    fields: dict = {}
    _flatten("", body, fields)
    row.update({k: v for k, v in fields.items() if k not in row})
    if result is not None:
        flat: dict = {}
        _flatten("", result, flat)
        row.update({k: v for k, v in flat.items() if k not in _ROW_HEAD})
    return row


def json_record(index: int, body: dict, ok: bool, result: dict | None, error: str, seconds: float) -> dict:
    """The JSON Lines record of one case: the case, its status and the full result."""
    return {
        "case": index,
        "input": body,
        "status": "ok" if ok else "error",
        "error": error,
        "seconds": round(seconds, 6),
        "result": result,
    }


def without_timings(value):
    """A result without its wall-clock fields (keys naming seconds or a per-second rate),
    to compare two runs of the same case: everything else is reproducible exactly."""
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if "seconds" not in k and "per_second" not in k}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def rows_csv(rows: list[dict]) -> str:
    """The rows as CSV; the header is every column in order of first appearance."""
    columns: dict[str, None] = dict.fromkeys(_ROW_HEAD)
    for row in rows:
        columns.update(dict.fromkeys(row))
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=list(columns), lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    return out.getvalue()


def rows_jsonl(records: list[dict]) -> str:
    return "".join(json.dumps(r, separators=(",", ":")) + "\n" for r in records)


def _number(value, column: str) -> float:
    try:
        return float(Fraction(str(value)))
    except (ValueError, ZeroDivisionError):
        raise InvalidInput(column, f"not a number in this column: {value!r}") from None


def _sort_key(label: str) -> tuple:
    try:
        return (0, Fraction(label), label)
    except (ValueError, ZeroDivisionError):
        return (1, 0, label)


def _proven(row: dict) -> bool:
    value = row.get("proven", True)
    return value is True or str(value).lower() == "true"


def _series(rows: list[dict], x: str, y: str, by: str | None) -> dict[str, list[tuple[float, float, float | None]]]:
    """Per group, (x, y, lower end) points; the lower end is None for a proven y (an
    unproven efficiency is the interval [lower_bound, efficiency], lower_bound 0 if none)."""
    groups: dict[str, list[tuple[float, float, float | None]]] = {}
    for r in rows:
        low = None
        if y == "efficiency" and not _proven(r):
            bound = r.get("lower_bound")
            low = 0.0 if bound in (None, "") else _number(bound, "lower_bound")
        groups.setdefault("" if by is None else str(r[by]), []).append((_number(r[x], x), _number(r[y], y), low))
    return groups


def plot_rows(
    rows: list[dict], *, x: str, y: str = "efficiency", by: str | None = None, fmt: str = "png", title: str = ""
) -> bytes:
    """``y`` against ``x`` over the rows that succeeded, one line per value of ``by``.  An
    unproven efficiency is drawn as its interval [lower bound, attack] (a bar with an open
    marker at the attack), never as a point of the line."""
    from matplotlib.figure import Figure

    ok = [r for r in rows if r.get("status") == "ok"]
    for column in (x, y, by):
        if column is not None and ok and column not in ok[0]:
            raise InvalidInput(column, f"no such column; columns: {', '.join(ok[0])}")
    fig = Figure(figsize=(7, 4.5), dpi=100)
    ax = fig.subplots()
    unproven = False
    for label, points in sorted(_series(ok, x, y, by).items(), key=lambda kv: _sort_key(kv[0])):
        points.sort()
        proven = [p for p in points if p[2] is None]
        line = ax.plot(
            [p[0] for p in proven], [p[1] for p in proven], marker="o", ms=3, label=f"{by} = {label}" if by else None
        )[0]
        cut = [(px, py, low) for px, py, low in points if low is not None]
        if cut:
            unproven = True
            ax.vlines(
                [p[0] for p in cut], [p[2] for p in cut], [p[1] for p in cut], colors=line.get_color(), lw=2, alpha=0.6
            )
            ax.plot(
                [p[0] for p in cut],
                [p[1] for p in cut],
                ls="none",
                marker="o",
                ms=5,
                mfc="white",
                color=line.get_color(),
            )
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    ax.set_title(title or f"{y} against {x}")
    ax.grid(alpha=0.3)
    if unproven:
        ax.plot([], [], ls="none", marker="o", mfc="white", color="0.3", label="not proven: [lower bound, attack]")
    if by or unproven:
        ax.legend()
    out = io.BytesIO()
    fig.savefig(out, format=fmt, bbox_inches="tight")
    return out.getvalue()
