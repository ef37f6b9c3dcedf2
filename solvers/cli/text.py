"""How the command line reads agents and prints results: labels and indices from flags,
abbreviated profiles and label lists, efficiencies with their intervals."""

from __future__ import annotations

import json
from fractions import Fraction

from ..errors import InvalidInput

__all__ = [
    "PROFILE_SHOWN",
    "dump_json",
    "efficiency_text",
    "ring_indices",
    "parse_tokens",
    "graph_labels",
    "shown_profile",
    "shown_labels",
]


def efficiency_text(value, lower, proven: bool) -> str:
    """ "efficiency = v ≈ …" when proven, else the interval [lower, v] it lies in."""
    if proven:
        return f"efficiency = {value}  ≈ {float(value):.6f}"
    low = Fraction(0) if lower is None else lower
    return f"efficiency ∈ [{low}, {value}]  ≈ [{float(low):.6f}, {float(value):.6f}]"


def ring_indices(tokens: list, field: str) -> tuple[int, ...]:
    """Ring agents 0..n−1 named by ``tokens`` (see :func:`_tokens`)."""
    try:
        return tuple(int(t) for t in tokens)
    except ValueError:
        raise InvalidInput(field, f"expected agent indices 0..n−1, got {tokens!r}") from None


def parse_tokens(text: str, field: str) -> list:
    """The labels of "a,b,3" or of a JSON list ``["0,1", "0,2"]``."""
    if not text.lstrip().startswith("["):
        return [t.strip() for t in text.split(",") if t.strip()]
    try:
        items = json.loads(text)
    except json.JSONDecodeError as err:
        raise InvalidInput(field, f"expected a JSON list of labels: {err}") from None
    if not isinstance(items, list) or not all(isinstance(t, (str, int)) and not isinstance(t, bool) for t in items):
        raise InvalidInput(field, "expected a JSON list of labels (strings or integers)")
    return items


def graph_labels(graph, tokens: list, field: str) -> tuple:
    """The graph's agents named by ``tokens``: a label as written (or its text, "0,2" for
    the grid agent (0, 2)), else the integer it spells."""
    out = []
    for token in tokens:
        for candidate in (token, int(token) if isinstance(token, str) and token.lstrip("-").isdigit() else None):
            if candidate is not None:
                try:
                    out.append(graph.labels[graph.index(candidate)])
                    break
                except InvalidInput:
                    continue
        else:
            raise InvalidInput(field, f"no agent labelled {token!r} in the graph")
    return tuple(out)


PROFILE_SHOWN = 80  # agents of a profile or a list printed in full; --json prints everything


def shown_profile(profile: str) -> str:
    """A profile as printed: whole up to 80 agents, else its start and its length."""
    if len(profile) <= PROFILE_SHOWN:
        return profile
    return f"{profile[: PROFILE_SHOWN - 20]}… ({len(profile)} agents; --json prints them all)"


def shown_labels(labels) -> str:
    """Labels as printed: separated by spaces, one with a space, comma or quote in JSON
    quotes; past 80 labels, the count of the rest."""
    from ..graph.read.graphs import label_text

    def one(lab) -> str:
        text = str(label_text(lab))
        return json.dumps(text, ensure_ascii=False) if any(c in text for c in ' ,"') or not text else text

    labels = list(labels)
    head = " ".join(one(lab) for lab in labels[:PROFILE_SHOWN])
    more = len(labels) - PROFILE_SHOWN
    return (head + (f" … and {more} more" if more > 0 else "")) or "-"


def dump_json(data) -> None:
    """``data`` printed as indented JSON (the HTTP API's shapes)."""
    print(json.dumps(data, indent=2))
