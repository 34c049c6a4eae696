"""The mechanism description: the hub every other part of havmj reads.

A mechanism is a set of point masses (``Body``), each with one translational degree of freedom
along z, joined by ``Link`` elements: a linear spring (N/m) and a viscous damper (N·s/m) in parallel.
A link joins two bodies, or a body and ``ground`` (fixed), or a body and ``base`` (the support that
moves with the excitation ``z(t) = Z0 cos(w t)``, m).

With ``z`` the DOF vector in body order, the equations of motion are

    M z'' + C z' + K z = kb z(t) + cb z'(t),

where ``kb`` and ``cb`` are the base-forcing vectors (N/m and N·s/m). Damping enters through a
Rayleigh dissipation function with the same structure as the potential energy (ERRATA point 2), and
a base link forces its body with ``k z + c z'`` (ERRATA point 1).

The TOML form (SI units)::

    name = "my-variant"
    [[body]]
    name = "z0"
    mass = 6.015            # kg
    position = [0, 0, 0.3]  # m, optional, only for display
    role = "arm"            # optional: what the body is in a hand-arm model (see ROLES)
    [[link]]
    name = "k0"
    from = "z0"
    to = "ground"           # a body name, "ground" or "base"
    stiffness = 7567.0      # N/m
    damping = 106.0         # N s/m

Body order in the file is DOF order.
"""

from __future__ import annotations

import math
import re
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import tomli_w

from havmj import outputs
from havmj.errors import HavmjError, check_number

GROUND = "ground"
BASE = "base"
RESERVED = (GROUND, BASE)

#: What a body can be in a hand-arm model. Roles let generic code (transmissibility, ISO 10819,
#: MJCF visuals, rerun) find "the palm" of any mechanism without knowing its DOF names; each role
#: is held by at most one body. The paper's assignment (``zp`` is the palm, ...) lives in
#: ``havmj.hand_arm``.
ROLES = ("arm", "palm", "fingers", "palm_tissue", "finger_tissue", "handle")

#: Spacing (m) of bodies laid out along x when the mechanism gives them no position.
LAYOUT_SPACING = 0.1

#: Documented limits on element values (SI). Beyond them the system matrices are so badly scaled
#: that no solver here can be trusted in double precision (and MuJoCo refuses masses below
#: 1e-15 kg): a value outside is refused, not computed with.
MASS_LIMITS_KG = (1e-9, 1e6)
STIFFNESS_MAX_N_PER_M = 1e12
DAMPING_MAX_N_S_PER_M = 1e9
#: Most bodies a mechanism may have (the exact solvers are O(n^3) per frequency, MuJoCo's step
#: O(n^2) with the tendons here).
MAX_BODIES = 100
#: A mechanism name: letters, digits, ``_ . + -`` (no ``--``, which XML comments forbid), at most
#: 64 characters; it names the MJCF model and its default class, so it must not be one of the
#: class names MuJoCo and havmj use.
NAME_PATTERN = re.compile(r"[A-Za-z0-9](?:[A-Za-z0-9_.+]|-(?!-))*")
MAX_NAME_LENGTH = 64
RESERVED_MODEL_NAMES = ("main", "visual")


def check_model_name(name: object, where: str = "mechanism") -> str:
    """A valid mechanism name (see ``NAME_PATTERN``), else a one-line ``HavmjError``."""
    if not isinstance(name, str) or not name:
        raise HavmjError(f"{where}: 'name' must be a non-empty string, got {name!r}")
    if len(name) > MAX_NAME_LENGTH or not NAME_PATTERN.fullmatch(name):
        raise HavmjError(
            f"{where}: name {name!r} must be at most {MAX_NAME_LENGTH} letters, digits or '_ . + -' "
            "(starting with a letter or digit, no '--'), so that it is safe in MJCF, CSV and JSON"
        )
    if name in RESERVED_MODEL_NAMES:
        raise HavmjError(f"{where}: name {name!r} is reserved (MJCF default class names: main, visual)")
    return name


@dataclass(frozen=True)
class Body:
    """A point mass with one slide DOF along z.

    Parameters
    ----------
    name : DOF name, e.g. ``"zp"``.
    mass : kg, finite and > 0.
    position : optional display position (x, y, z) in m (rerun and MJCF layout only).
    role : optional role in a hand-arm model, one of ``ROLES``.
    """

    name: str
    mass: float
    position: tuple[float, float, float] | None = None
    role: str | None = None


@dataclass(frozen=True)
class Link:
    """A spring and a damper in parallel between ``a`` and ``b`` (body names, ``ground`` or ``base``).

    The link's elongation is ``z_a - z_b``; ``stiffness`` in N/m and ``damping`` in N·s/m, both
    finite and >= 0, not both 0.
    """

    name: str
    a: str
    b: str
    stiffness: float
    damping: float


@dataclass(frozen=True)
class SystemMatrices:
    """Second-order system ``M z'' + C z' + K z = kb z(t) + cb z'(t)``.

    Shapes: ``M, C, K`` are ``(..., n, n)`` and ``kb, cb`` are ``(..., n)``; the leading axes, if
    any, index a batch of designs. Units: kg, N·s/m, N/m, N/m, N·s/m.
    """

    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    kb: np.ndarray
    cb: np.ndarray
    dofs: tuple[str, ...] = ()
    roles: Mapping[str, str] = field(default_factory=dict)

    @property
    def n_dof(self) -> int:
        return self.M.shape[-1]

    def dof_of(self, role: str) -> str:
        """The DOF that plays ``role`` (one of ``ROLES``); a one-line error if none does."""
        return role_dof(self.roles, role, "system")

    def index_of(self, role: str) -> int:
        """Position in the DOF vector of the body that plays ``role``."""
        return self.dofs.index(self.dof_of(role))


def role_dof(roles: Mapping[str, str], role: str, where: str) -> str:
    """``roles[role]`` (role -> DOF name), or a one-line ``HavmjError`` naming what is missing."""
    if role not in roles:
        have = ", ".join(f"{r}={d}" for r, d in roles.items()) or "none"
        raise HavmjError(f"{where}: no body has the role {role!r} (roles: {have})")
    return roles[role]


def as_system(system: Mechanism | SystemMatrices) -> SystemMatrices:
    """The system matrices of a mechanism, or ``system`` itself if it already is one."""
    return system.matrices() if isinstance(system, Mechanism) else system


def assemble(
    incidence: np.ndarray,
    base: np.ndarray,
    masses: np.ndarray,
    stiffness: np.ndarray,
    damping: np.ndarray,
    dofs: tuple[str, ...] = (),
    roles: Mapping[str, str] | None = None,
) -> SystemMatrices:
    """Assemble the system matrices from link incidence and (batches of) element values.

    Parameters
    ----------
    incidence : ``(L, n)``; row ``l`` has +1 at link l's ``a`` body and -1 at its ``b`` body.
    base : ``(L,)``; the coefficient of the base motion in link l's elongation (+1 if ``a`` is
        ``base``, -1 if ``b`` is, else 0).
    masses : ``(..., n)`` kg.
    stiffness, damping : ``(..., L)`` N/m and N·s/m.

    The potential energy is ``sum_l k_l (G_l z + beta_l z_b)^2 / 2``, hence ``K = G^T diag(k) G``
    and ``kb = -G^T (k * beta)``; damping likewise through the Rayleigh function.
    """
    G = np.asarray(incidence, dtype=float)
    beta = np.asarray(base, dtype=float)
    masses = np.asarray(masses, dtype=float)
    stiffness = np.asarray(stiffness, dtype=float)
    damping = np.asarray(damping, dtype=float)
    eye = np.eye(G.shape[1])
    M = masses[..., :, None] * eye
    K = np.einsum("li,...l,lj->...ij", G, stiffness, G)
    C = np.einsum("li,...l,lj->...ij", G, damping, G)
    kb = -np.einsum("li,...l->...i", G, stiffness * beta)
    cb = -np.einsum("li,...l->...i", G, damping * beta)
    return SystemMatrices(M, C, K, kb, cb, tuple(dofs), dict(roles or {}))


def incidence(ends: list[tuple[str, str]], dofs: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray]:
    """``(G, beta)`` for links with ends ``(a, b)`` over DOFs ``dofs``: ``G`` ``(L, n)`` has +1 at
    ``a`` and -1 at ``b``; ``beta`` ``(L,)`` is +1 where ``a`` is ``base``, -1 where ``b`` is (see
    ``assemble``). ``ground`` contributes nothing."""
    index = {d: i for i, d in enumerate(dofs)}
    G = np.zeros((len(ends), len(dofs)))
    beta = np.zeros(len(ends))
    for row, pair in enumerate(ends):
        for end, sign in zip(pair, (1.0, -1.0), strict=True):
            if end == BASE:
                beta[row] = sign
            elif end != GROUND:
                G[row, index[end]] = sign
    return G, beta


@dataclass(frozen=True)
class Mechanism:
    """Bodies and links of a lumped model; validated on construction.

    ``bodies`` are in DOF order. Every body must be connected, through links, to ``ground`` or
    ``base``, so that the stiffness or damping matrix makes the system well posed.
    """

    name: str
    bodies: tuple[Body, ...]
    links: tuple[Link, ...]
    source: str = field(default="", compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "bodies", tuple(self.bodies))
        object.__setattr__(self, "links", tuple(self.links))
        self._validate()

    # --- validation -------------------------------------------------------------------------
    def _validate(self) -> None:
        check_model_name(self.name)
        where = f"mechanism {self.name!r}"
        if not self.bodies:
            raise HavmjError(f"{where}: needs at least one [[body]]")
        if len(self.bodies) > MAX_BODIES:
            raise HavmjError(f"{where}: {len(self.bodies)} bodies; at most {MAX_BODIES}")
        names: set[str] = set()
        roles: dict[str, str] = {}
        for body in self.bodies:
            if not isinstance(body.name, str) or not body.name.isidentifier():
                raise HavmjError(f"{where}: body name must be an identifier, got {body.name!r}")
            if body.name in RESERVED:
                raise HavmjError(f"{where}: body name {body.name!r} is reserved")
            if body.name in names:
                raise HavmjError(f"{where}: duplicate body name {body.name!r}")
            names.add(body.name)
            lo, hi = MASS_LIMITS_KG
            check_number(body.mass, f"{where}: body {body.name!r}: mass", "kg", low=lo, high=hi)
            if body.role is not None:
                if not isinstance(body.role, str) or body.role not in ROLES:
                    raise HavmjError(
                        f"{where}: body {body.name!r}: role must be one of {', '.join(ROLES)}, "
                        f"got {body.role!r}"
                    )
                if body.role in roles:
                    raise HavmjError(
                        f"{where}: body {body.name!r}: role {body.role!r} is already body "
                        f"{roles[body.role]!r}'s"
                    )
                roles[body.role] = body.name
            if body.position is not None:
                p = body.position
                if len(p) != 3 or not all(
                    isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in p
                ):
                    raise HavmjError(
                        f"{where}: body {body.name!r}: position must be [x, y, z] in m, got {p!r}"
                    )
        link_names: set[str] = set()
        for link in self.links:
            lw = f"{where}: link {link.name!r}"
            if not isinstance(link.name, str) or not link.name.isidentifier():
                raise HavmjError(f"{where}: link name must be an identifier, got {link.name!r}")
            if link.name in link_names or link.name in names:
                raise HavmjError(f"{where}: duplicate element name {link.name!r}")
            link_names.add(link.name)
            for end, key in ((link.a, "from"), (link.b, "to")):
                if not isinstance(end, str):
                    raise HavmjError(f"{lw}: '{key}' must be a body name, 'ground' or 'base', got {end!r}")
                if end not in names and end not in RESERVED:
                    raise HavmjError(f"{lw}: '{key}' names unknown body {end!r}")
            if link.a == link.b:
                raise HavmjError(f"{lw}: joins {link.a!r} to itself")
            if link.a in RESERVED and link.b in RESERVED:
                raise HavmjError(f"{lw}: joins {link.a!r} to {link.b!r}; one end must be a body")
            k = check_number(
                link.stiffness, f"{lw}: stiffness", "N/m", positive=False, high=STIFFNESS_MAX_N_PER_M
            )
            c = check_number(
                link.damping, f"{lw}: damping", "N s/m", positive=False, high=DAMPING_MAX_N_S_PER_M
            )
            if k == 0 and c == 0:
                raise HavmjError(f"{lw}: stiffness and damping are both 0")
        self._check_anchored()

    def _check_anchored(self) -> None:
        adjacent: dict[str, set[str]] = {b.name: set() for b in self.bodies}
        anchored: set[str] = set()
        for link in self.links:
            for x, y in ((link.a, link.b), (link.b, link.a)):
                if x in adjacent:
                    if y in RESERVED:
                        anchored.add(x)
                    else:
                        adjacent[x].add(y)
        seen = set(anchored)
        stack = list(anchored)
        while stack:
            for nxt in adjacent[stack.pop()] - seen:
                seen.add(nxt)
                stack.append(nxt)
        floating = [b.name for b in self.bodies if b.name not in seen]
        if floating:
            raise HavmjError(
                f"mechanism {self.name!r}: body {floating[0]!r} has no path of links to "
                "'ground' or 'base' (the model would drift)"
            )

    # --- views ------------------------------------------------------------------------------
    @property
    def dofs(self) -> tuple[str, ...]:
        """DOF names in order."""
        return tuple(b.name for b in self.bodies)

    @property
    def n_dof(self) -> int:
        return len(self.bodies)

    def index(self, dof: str) -> int:
        """Position of a DOF in the state vector."""
        try:
            return self.dofs.index(dof)
        except ValueError:
            raise HavmjError(
                f"mechanism {self.name!r}: unknown DOF {dof!r} (has {', '.join(self.dofs)})"
            ) from None

    @property
    def roles(self) -> dict[str, str]:
        """Role -> DOF name, for the bodies that have a role."""
        return {b.role: b.name for b in self.bodies if b.role is not None}

    def dof_of(self, role: str) -> str:
        """The DOF that plays ``role`` (one of ``ROLES``); a one-line error if none does."""
        return role_dof(self.roles, role, f"mechanism {self.name!r}")

    def layout(self) -> dict[str, tuple[float, float, float]]:
        """Rest display position (x, y, z) in m of every body, the one rule MJCF visuals and rerun
        share: a body's ``position`` as given; the others in DOF order in a row along x,
        ``LAYOUT_SPACING`` m apart, centred on 0 if no body has a position, else to the right of the
        rightmost positioned body."""
        given = {b.name: tuple(float(v) for v in b.position) for b in self.bodies if b.position is not None}
        missing = [b.name for b in self.bodies if b.position is None]
        if given:
            x0 = max(p[0] for p in given.values()) + LAYOUT_SPACING
        else:
            x0 = -LAYOUT_SPACING * (len(missing) - 1) / 2
        placed = {name: (round(x0 + LAYOUT_SPACING * i, 9), 0.0, 0.0) for i, name in enumerate(missing)}
        return {b.name: (given | placed)[b.name] for b in self.bodies}

    def body(self, name: str) -> Body:
        return self.bodies[self.index(name)]

    def link(self, name: str) -> Link:
        for link in self.links:
            if link.name == name:
                return link
        raise HavmjError(f"mechanism {self.name!r}: unknown link {name!r}")

    def incidence(self) -> tuple[np.ndarray, np.ndarray]:
        """``(G, beta)``: link-body incidence ``(L, n)`` and base coefficients ``(L,)``."""
        return incidence([(link.a, link.b) for link in self.links], self.dofs)

    def matrices(self) -> SystemMatrices:
        """Mass, damping, stiffness matrices ``(n, n)`` and base-forcing vectors ``(n,)``."""
        G, beta = self.incidence()
        return assemble(
            G,
            beta,
            [b.mass for b in self.bodies],
            [link.stiffness for link in self.links],
            [link.damping for link in self.links],
            self.dofs,
            self.roles,
        )

    # --- TOML -------------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"name": self.name, "body": [], "link": []}
        for b in self.bodies:
            entry: dict[str, Any] = {"name": b.name, "mass": b.mass}
            if b.position is not None:
                entry["position"] = [float(v) for v in b.position]
            if b.role is not None:
                entry["role"] = b.role
            out["body"].append(entry)
        for link in self.links:
            out["link"].append(
                {
                    "name": link.name,
                    "from": link.a,
                    "to": link.b,
                    "stiffness": link.stiffness,
                    "damping": link.damping,
                }
            )
        return out

    def to_toml(self) -> str:
        header = (
            f"# havmj mechanism {self.name!r}: masses in kg, stiffness in N/m, damping in N s/m,\n"
            "# positions in m (display only). Body order is DOF order.\n"
        )
        return header + tomli_w.dumps(self.to_dict())

    def save(self, path: str | Path) -> None:
        """Write the TOML form to ``path`` (atomically)."""
        outputs.write_text(path, self.to_toml())

    @classmethod
    def from_dict(cls, data: dict[str, Any], source: str = "") -> Mechanism:
        where = f"mechanism file {source}" if source else "mechanism"
        if not isinstance(data, dict):
            raise HavmjError(f"{where}: expected a table at the top level")
        unknown = set(data) - {"name", "body", "link"}
        if unknown:
            raise HavmjError(f"{where}: unknown key {sorted(unknown)[0]!r} at top level")
        if "name" not in data:
            raise HavmjError(f"{where}: missing field 'name'")
        bodies = [_body_from(entry, i, where) for i, entry in enumerate(_tables(data, "body", where))]
        links = [_link_from(entry, i, where) for i, entry in enumerate(_tables(data, "link", where))]
        return cls(data["name"], tuple(bodies), tuple(links), source=source)

    @classmethod
    def load(cls, path: str | Path) -> Mechanism:
        """Read a mechanism TOML file; any problem raises a one-line ``HavmjError``."""
        return cls.from_dict(read_toml(path), source=str(path))


#: Largest input file havmj reads (bytes): parameter, mechanism, bounds and population files are small.
MAX_INPUT_BYTES = 10_000_000


def read_toml(path: str | Path) -> dict[str, Any]:
    """Parse a TOML file, turning I/O and syntax errors into one-line ``HavmjError``."""
    p = Path(path)
    try:
        data = p.read_bytes()
    except OSError as exc:
        raise HavmjError(f"cannot read {str(p)!r}: {exc.strerror or exc}") from None
    if len(data) > MAX_INPUT_BYTES:
        raise HavmjError(f"{p}: {len(data)} bytes; input files may have at most {MAX_INPUT_BYTES}")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise HavmjError(f"{p}: not UTF-8 text (byte {exc.start}); expected a TOML file") from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise HavmjError(f"{p}: malformed TOML: {' '.join(str(exc).split())}") from None


def _tables(data: dict[str, Any], key: str, where: str) -> list[dict[str, Any]]:
    entries = data.get(key, [])
    if not isinstance(entries, list) or not all(isinstance(e, dict) for e in entries):
        raise HavmjError(f"{where}: '{key}' must be an array of tables ([[{key}]])")
    return entries


def _require(entry: dict[str, Any], keys: tuple[str, ...], optional: tuple[str, ...], where: str):
    for k in keys:
        if k not in entry:
            raise HavmjError(f"{where}: missing field {k!r}")
    unknown = set(entry) - set(keys) - set(optional)
    if unknown:
        raise HavmjError(f"{where}: unknown field {sorted(unknown)[0]!r}")


def _body_from(entry: dict[str, Any], i: int, where: str) -> Body:
    label = f"{where}: body[{i}]" + (f" {entry['name']!r}" if "name" in entry else "")
    _require(entry, ("name", "mass"), ("position", "role"), label)
    pos = entry.get("position")
    if pos is not None:
        if not isinstance(pos, list):
            raise HavmjError(f"{label}: position must be [x, y, z] in m, got {pos!r}")
        pos = tuple(pos)
    return Body(entry["name"], entry["mass"], pos, entry.get("role"))


def _link_from(entry: dict[str, Any], i: int, where: str) -> Link:
    label = f"{where}: link[{i}]" + (f" {entry['name']!r}" if "name" in entry else "")
    _require(entry, ("name", "from", "to"), ("stiffness", "damping"), label)
    if "stiffness" not in entry and "damping" not in entry:
        raise HavmjError(f"{label}: needs 'stiffness' (N/m) or 'damping' (N s/m)")
    return Link(
        entry["name"], entry["from"], entry["to"], entry.get("stiffness", 0.0), entry.get("damping", 0.0)
    )
