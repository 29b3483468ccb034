"""Every parameter with its default, valid range and meaning: the commented config.toml a run
writes, and ``python -m sumo_acodwa params``. Reads the ``doc``/range metadata of config.py."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import fields
from typing import Any

from sumo_acodwa.config import Config, toml_value


def valid_range(meta: dict[str, Any], default: Any) -> str:
    """The valid values of a field, e.g. ``(0, 30]``, ``>= 1``, ``aco | astar``, ``true | false``."""
    if meta.get("choices"):
        return " | ".join(meta["choices"])
    if isinstance(default, bool):
        return "true | false"
    if isinstance(default, tuple):
        return "list of numbers in (0, 1]"
    lo, hi = meta.get("lo"), meta.get("hi")
    if lo is None and hi is None:
        return "any"
    left = "(" if meta.get("lo_open") else "["
    return f"{left}{lo:g}, {hi:g}]" if lo is not None and hi is not None else (
        f"{'>' if meta.get('lo_open') else '>='} {lo:g}" if lo is not None else f"<= {hi:g}")


def parameters(cfg: Config | None = None) -> Iterator[tuple[str, str, Any, Any, str, str]]:
    """(section, name, value in ``cfg``, default, valid range, meaning) of every parameter."""
    cfg = cfg or Config()
    for sec in fields(Config):
        obj = getattr(cfg, sec.name)
        for f in fields(obj):
            yield (sec.name, f.name, getattr(obj, f.name), f.default, valid_range(dict(f.metadata), f.default),
                   f.metadata.get("doc", ""))


def documented_toml(cfg: Config, header: str = "") -> str:
    """``cfg`` as TOML, each parameter preceded by a comment with its meaning, range and default;
    section docstrings head their tables. load_config reads it back unchanged."""
    lines = [f"# {line}" for line in header.splitlines()] if header else []
    section = None
    for sec, name, value, default, rng, doc in parameters(cfg):
        if sec != section:
            section = sec
            if lines:
                lines.append("")
            cls_doc = (type(getattr(cfg, sec)).__doc__ or "").strip().splitlines()
            if cls_doc:
                lines.append(f"# {cls_doc[0]}")
            lines.append(f"[{sec}]")
        note = f"{doc}; " if doc else ""
        changed = "" if value == default else "  (CHANGED)"
        lines.append(f"# {note}valid {rng}; default {toml_value(default)}{changed}")
        lines.append(f"{name} = {toml_value(value)}")
    return "\n".join(lines) + "\n"


def params_text() -> str:
    """The ``params`` command's listing: one block per section, one line per parameter."""
    out = []
    section = None
    for sec, name, _, default, rng, doc in parameters():
        if sec != section:
            section = sec
            cls_doc = (type(getattr(Config(), sec)).__doc__ or "").strip().splitlines()
            out.append(f"\n[{sec}]" + (f"  {cls_doc[0]}" if cls_doc else ""))
        out.append(f"  {sec}.{name} = {toml_value(default)}   valid {rng}\n      {doc}")
    out.append("\nChange one with --set SECTION.NAME=VALUE, or give a TOML file with --config "
               "(a run's config.toml is one).")
    return "\n".join(out).lstrip("\n") + "\n"


def differences(cfg: Config) -> dict[str, Any]:
    """``{"section.name": value}`` of every parameter of ``cfg`` that differs from the default."""
    return {f"{sec}.{name}": value for sec, name, value, default, _, _ in parameters(cfg) if value != default}
