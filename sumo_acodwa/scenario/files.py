"""Reading SUMO scenario files safely, before SUMO sees them.

:func:`read_scenario` follows a ``.sumocfg`` to its net, route and additional
files, refuses XML with entity or DOCTYPE declarations (an entity bomb would
otherwise be expanded into memory), decompresses gzipped files (``.net.xml.gz``,
as SUMO does; capped in size), checks that every file exists and is
well-formed XML, and finds the ego vehicle with its ``start`` and ``goal``
params. Every problem is a :class:`~sumo_acodwa.errors.ScenarioError` whose
message names the file (and line) at fault.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
import zlib
from dataclasses import dataclass
from pathlib import Path

from sumo_acodwa.errors import EgoNotFoundError, ScenarioError

_DECL = re.compile(rb"<!\s*(ENTITY|DOCTYPE)", re.IGNORECASE)
_GZIP_MAGIC = b"\x1f\x8b"
#: largest decompressed size [bytes] of a gzipped scenario file
MAX_GUNZIP_BYTES = 2 << 30


def parse_xml(path: Path, what: str) -> ET.Element:
    """Parse a file after refusing entity/DOCTYPE declarations; errors name the file."""
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise ScenarioError(f"{what} not found: {path}") from None
    except IsADirectoryError:
        raise ScenarioError(f"{what} is a directory, not a file: {path}") from None
    except OSError as exc:
        raise ScenarioError(f"{what} {path} cannot be read: {exc.strerror}") from None
    if raw[:2] == _GZIP_MAGIC:  # SUMO reads gzipped files (.net.xml.gz) natively, whatever their name
        raw = _gunzip(raw, path, what)
    m = _DECL.search(raw)
    if m:
        line = raw.count(b"\n", 0, m.start()) + 1
        raise ScenarioError(f"{what} {path} line {line}: XML {m.group(1).decode().upper()} declarations are refused "
                            "(entity expansion is not allowed)")
    try:
        return ET.fromstring(raw)
    except ET.ParseError as exc:
        line, col = exc.position
        raise ScenarioError(f"malformed XML in {what} {path}: line {line}, column {col}: {_reason(exc)}") from None


def _gunzip(raw: bytes, path: Path, what: str) -> bytes:
    """Decompress, refusing more than ``MAX_GUNZIP_BYTES`` (a gzip bomb) and corrupt data."""
    out, rest = bytearray(), raw
    while rest:  # SUMO writes gzip files of several members
        d = zlib.decompressobj(wbits=16 + zlib.MAX_WBITS)
        try:
            out += d.decompress(rest, MAX_GUNZIP_BYTES + 1 - len(out))
        except zlib.error as exc:
            raise ScenarioError(f"{what} {path} is not valid gzip data: {exc}") from None
        if len(out) > MAX_GUNZIP_BYTES or d.unconsumed_tail:
            raise ScenarioError(f"{what} {path} decompresses to more than {MAX_GUNZIP_BYTES >> 20} MiB; refused")
        if not d.eof:
            raise ScenarioError(f"{what} {path} is truncated gzip data")
        rest = d.unused_data
    return bytes(out)


def _reason(exc: ET.ParseError) -> str:
    return str(exc).split(":")[0]


@dataclass(frozen=True)
class EgoSpec:
    """The ego vehicle as the route file defines it."""

    id: str
    depart_s: float
    params: dict[str, str]
    route_file: Path

    def point_param(self, key: str, n: int) -> tuple[float, ...] | None:
        """A param of ``n`` (or ``n + 1``) comma-separated numbers, e.g. ``goal="X,Y"``."""
        raw = self.params.get(key)
        return None if raw is None else parse_point(raw, key, n, self.id, str(self.route_file))


def parse_point(raw: str, key: str, n: int, ego_id: str, where: str) -> tuple[float, ...]:
    """A param value of ``n`` (or, for ``start``, ``n + 1``) comma-separated finite numbers; ScenarioError
    naming the ego and ``where`` the param stands otherwise."""
    try:
        vals = tuple(float(v) for v in raw.replace(" ", "").split(","))
    except ValueError:
        raise ScenarioError(f"ego {ego_id!r}: param {key}={raw!r} in {where} is not a list of numbers") from None
    if len(vals) not in (n, n + 1) or not all(v == v and abs(v) != float("inf") for v in vals):
        raise ScenarioError(f"ego {ego_id!r}: param {key}={raw!r} in {where} must be "
                            f"{n} numbers" + (f" (or {n + 1})" if key == "start" else ""))
    return vals


@dataclass(frozen=True)
class Scenario:
    """What a .sumocfg names."""

    cfg: Path
    name: str
    net: Path
    routes: tuple[Path, ...]
    additionals: tuple[Path, ...]
    begin_s: float
    end_s: float | None
    step_length_s: float
    ego: EgoSpec


def _values(root: ET.Element, key: str) -> list[str]:
    out: list[str] = []
    for el in root.iter(key):
        v = el.get("value", el.text or "")
        out.extend(x for x in re.split(r"[,\s]+", v.strip()) if x)
    return out


def _number(root: ET.Element, key: str, default: float | None, cfg: Path) -> float | None:
    vals = _values(root, key)
    if not vals:
        return default
    try:
        return float(vals[0])
    except ValueError:
        raise ScenarioError(f"{cfg}: <{key}> value {vals[0]!r} is not a number") from None


def read_scenario(cfg_path: str | Path, ego_id: str | None = "ego") -> Scenario:
    """Check a scenario and everything it references; find the ego (``None``: no ego is looked for,
    the egos come from a fleet as they depart; ``Scenario.ego`` is then an empty placeholder)."""
    cfg = Path(cfg_path)
    if not cfg.exists():
        raise ScenarioError(f"scenario file not found: {cfg}")
    root = parse_xml(cfg, "scenario file")
    if root.tag not in ("configuration", "sumoConfiguration"):
        raise ScenarioError(f"{cfg} is not a SUMO configuration (root element <{root.tag}>)")
    base = cfg.parent
    nets = _values(root, "net-file")
    if not nets:
        raise ScenarioError(f"{cfg} names no net-file")
    net = (base / nets[0]).resolve()
    parse_xml(net, "net file")
    routes = tuple((base / p).resolve() for p in _values(root, "route-files"))
    adds = tuple((base / p).resolve() for p in _values(root, "additional-files"))
    ego: EgoSpec | None = None
    for r in routes:
        rroot = parse_xml(r, "route file")
        ego = ego or (_find_ego(rroot, ego_id, r) if ego_id is not None else None)
    for a in adds:
        aroot = parse_xml(a, "additional file")
        ego = ego or (_find_ego(aroot, ego_id, a) if ego_id is not None else None)
    if ego is None and ego_id is None:
        ego = EgoSpec("", 0.0, {}, cfg)
    if ego is None:
        where = ", ".join(str(p) for p in routes + adds) or "(no route or additional files)"
        raise EgoNotFoundError(f"no vehicle {ego_id!r} in {where}")
    end = _number(root, "end", None, cfg)
    step = _number(root, "step-length", 1.0, cfg)
    begin = _number(root, "begin", 0.0, cfg)
    if step is None or step <= 0:
        raise ScenarioError(f"{cfg}: step-length must be > 0")
    return Scenario(cfg.resolve(), cfg.stem, net, routes, adds, float(begin or 0.0), end, float(step), ego)


def find_vehicle(path: Path, vehicle_id: str) -> EgoSpec | None:
    """The vehicle (or trip) ``vehicle_id`` as the route or additional file ``path`` defines it, or None."""
    return _find_ego(parse_xml(path, "route file"), vehicle_id, path)


def _find_ego(root: ET.Element, ego_id: str, path: Path) -> EgoSpec | None:
    for tag in ("vehicle", "trip"):
        for el in root.iter(tag):
            if el.get("id") == ego_id:
                dep = el.get("depart", "0")
                try:
                    depart = float(dep)
                except ValueError:
                    depart = 0.0  # "triggered" and friends: SUMO decides
                params = {p.get("key", ""): p.get("value", "") for p in el.iter("param")}
                return EgoSpec(ego_id, depart, params, path)
    return None


def _route_roots(cfg_path: str | Path) -> list[ET.Element]:
    """The parsed route and additional files of a scenario, in the order SUMO reads them."""
    scn_root = parse_xml(Path(cfg_path), "scenario file")
    base = Path(cfg_path).parent
    return [parse_xml((base / p).resolve(), "route file")
            for p in [*_values(scn_root, "route-files"), *_values(scn_root, "additional-files")]]


def _marked(el: ET.Element, key: str) -> bool:
    """Whether ``el`` carries ``<param key=KEY value="1"/>`` (or true)."""
    return any(q.get("key") == key and q.get("value", "").strip().lower() in ("1", "true") for q in el.findall("param"))


def automated_vehicles(cfg_path: str | Path, key: str = "acodwa") -> list[str]:
    """Ids of the vehicles (and trips) of a scenario's route and additional files marked for the planner:
    the param ``key`` set to 1 (``<param key="acodwa" value="1"/>``) on the vehicle or on its vType;
    in file order."""
    roots = _route_roots(cfg_path)
    types = {el.get("id") for r in roots for el in r.iter("vType") if _marked(el, key)}
    ids = [el.get("id", "") for r in roots for el in r.iter() if el.tag in ("vehicle", "trip")
           and (_marked(el, key) or el.get("type") in types)]
    return [i for i in ids if i]


def fleet_sources(cfg_path: str | Path, key: str = "acodwa") -> tuple[list[str], set[str]]:
    """The flows of a scenario's route and additional files whose vehicles are marked for the planner
    (the param ``key`` set to 1 on the flow or on its vType), and the ids of every vType the files
    define (with SUMO's ``DEFAULT_VEHTYPE``)."""
    roots = _route_roots(cfg_path)
    types = {el.get("id", "") for r in roots for el in r.iter("vType")} | {"DEFAULT_VEHTYPE"}
    marked_types = {el.get("id") for r in roots for el in r.iter("vType") if _marked(el, key)}
    flows = [el.get("id", "") for r in roots for el in r.iter("flow")
             if _marked(el, key) or el.get("type") in marked_types]
    return [f for f in flows if f], types
