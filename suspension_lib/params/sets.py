"""Parameter sets of the suspension system: load, validate, convert, keep provenance.

A parameter set is data, not code: it lives in ``data/params/<name>.yaml``, every value in
SI with its unit and its provenance. This module never holds a thesis number as a default.

File layout (see ``data/params/README.md``)::

    name: optf
    title: ...
    description: ...
    used_by: {ch4: "why this set is used there"}
    listing:                      # optional: the Fortran constants, US customary
      program: OPTF
      constants: {M: "93.5/32.2", K: "12.*11.8", ...}   # evaluated in order
    parameters:
      mass_kg:
        value: 42.3767            # SI
        unit: kg
        provenance: listing       # listing | table | text | derived | assumed | calibrated
        source: "App. II, OPTF DIFFUN: M=93.5/32.2"
        us: {expression: M, unit: slug}   # checked against value at load
        note: "..."
      air_volume_m3:
        value: {table: "6.1", row: V0, column: existing}   # a thesis table's cell, read
        ...                                                # from data/thesis/ at load
    alternatives:                 # other published values of the same key
      mass_kg:
        - {label: text, value: 28.8, provenance: text, source: "§4.3"}

The public keys of the suspension system (per fork leg) are :data:`SYSTEM_KEYS`.
"""

from __future__ import annotations

import ast
import math
import operator
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from suspension_lib import thesis, units
from suspension_lib._resources import data_dir, load_yaml
from suspension_lib.params._input import ParameterError, read_text_file

PROVENANCE_KINDS = ("listing", "table", "text", "derived", "assumed", "calibrated", "user")
"""Allowed provenance kinds, from the most to the least direct."""

#: Relative tolerance between a stored SI value and its converted listing expression.
LISTING_CHECK_RTOL = 2e-5


@dataclass(frozen=True)
class KeySpec:
    """Description of one public system parameter key.

    Examples
    --------
    >>> from suspension_lib.params import SYSTEM_KEYS
    >>> spec = SYSTEM_KEYS["mass_kg"]
    >>> spec.unit, spec.minimum, spec.strict
    ('kg', 0.0, True)
    """

    unit: str
    description: str
    minimum: float = 0.0
    """Smallest allowed value."""
    strict: bool = False
    """``True`` when the minimum itself is excluded (value must be > minimum)."""


SYSTEM_KEYS: dict[str, KeySpec] = {
    "mass_kg": KeySpec("kg", "Sprung mass per fork leg m (eq. 2.50).", strict=True),
    "spring_rate_N_per_m": KeySpec("N/m", "Helical spring rate k (eq. 2.50)."),
    "seal_friction_N": KeySpec("N", "Seal Coulomb friction F_coul1 (eq. 2.49)."),
    "guide_friction_N": KeySpec(
        "N", "Guidance-bearing Coulomb friction of the test rig F_coul2 (eq. 4.3); 0 off the rig."
    ),
    "friction_band_m_per_s": KeySpec(
        "m/s", "Velocity band ε of the friction law (eq. 2.49).", strict=True
    ),
    "laminar_damping_N_s_per_m": KeySpec("N·s/m", "Laminar damping coefficient L (eq. 2.4)."),
    "quadratic_damping_compression_kg_per_m": KeySpec(
        "kg/m", "Quadratic damping T_p + T_or while compressing, ż > 0 (eq. 2.42)."
    ),
    "quadratic_damping_extension_kg_per_m": KeySpec(
        "kg/m", "Quadratic damping T_p + T_or while extending, ż < 0 (eq. 2.43)."
    ),
    "hydraulic_stop_damping_kg_per_m": KeySpec(
        "kg/m", "Hydraulic-stop coefficient T_hyd, acting for z ≥ Z_c (eq. 2.47)."
    ),
    "hydraulic_stop_travel_m": KeySpec("m", "Hydraulic-stop location Z_c (eq. 2.47)."),
    "air_gas_constant_J": KeySpec("J", "Isothermal gas constant MRT = p·V of the air (eq. 2.15)."),
    "air_volume_m3": KeySpec("m³", "Initial air volume V0 (eq. 2.44).", strict=True),
    "air_area_m2": KeySpec("m²", "Effective air-spring area A (eq. 2.46); 0 switches it off."),
    "atmospheric_pressure_Pa": KeySpec(
        "Pa", "Atmospheric (absolute) pressure p_at (eq. 2.18).", strict=True
    ),
    "max_travel_m": KeySpec("m", "Maximum allowable travel z_max (eq. 6.2).", strict=True),
}
"""The public parameter keys of the suspension system (per fork leg), with units and rules."""


def _entry_value(key: str, value: Any) -> float:
    """A parameter's ``value``: a number, or a cell of a thesis table named by reference.

    ``{table: "6.1", row: T, column: existing}`` is the published value itself, read from
    ``data/thesis/`` (:func:`suspension_lib.thesis.table_value`): a set that takes an input
    from a thesis table does not type the number again.
    """
    if isinstance(value, Mapping):
        if set(value) != {"table", "row", "column"}:
            raise ParameterError(
                f"{key}: a value taken from a thesis table is {{table, row, column}} "
                f"(got {dict(value)!r})"
            )
        try:
            value = thesis.table_value(str(value["table"]), str(value["row"]), str(value["column"]))
        except KeyError as exc:
            raise ParameterError(f"{key}: {exc.args[0]}") from None
    return _check_number(key, value)


def _check_number(key: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float | np.floating | np.integer):
        raise ParameterError(f"{key}: must be a number (got {value!r})")
    value = float(value)
    if not math.isfinite(value):
        raise ParameterError(f"{key}: must be finite (got {value!r})")
    return value


def check_keys(
    mapping: Mapping[str, Any], keys: Sequence[str] | Mapping[str, Any], complete: bool = True
) -> None:
    """Refuse unknown keys (and, with ``complete``, missing ones), naming the first.

    Raises
    ------
    ParameterError
        ``"<key>: unknown parameter key; valid keys: ..."`` or
        ``"<key>: missing parameter key (every key is required)"``.

    Examples
    --------
    >>> from suspension_lib.params import check_keys
    >>> check_keys({"a": 1.0}, ("a", "b"), complete=False)
    >>> check_keys({"c": 1.0}, ("a", "b"))  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    suspension_lib...ParameterError: c: unknown parameter key; valid keys: a, b
    >>> check_keys({"a": 1.0}, ("a", "b"))  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    suspension_lib...ParameterError: b: missing parameter key (every key is ...
    """
    unknown = sorted(set(mapping) - set(keys))
    if unknown:
        raise ParameterError(f"{unknown[0]}: unknown parameter key; valid keys: {', '.join(keys)}")
    missing = [k for k in keys if k not in mapping] if complete else []
    if missing:
        raise ParameterError(f"{missing[0]}: missing parameter key (every key is required)")


def parse_number(key: str, text: str) -> float:
    """Parse a command-line value for ``key``; raise :class:`ParameterError` if not a number.

    Examples
    --------
    >>> from suspension_lib.params import parse_number
    >>> parse_number("mass_kg", "28.78")
    28.78
    >>> parse_number("mass_kg", "heavy")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    suspension_lib...ParameterError: mass_kg: must be a number (got 'heavy')
    """
    try:
        value = float(text)
    except ValueError:
        raise ParameterError(f"{key}: must be a number (got {text!r})") from None
    return _check_number(key, value)


@dataclass(frozen=True)
class SystemParams:
    """Parameters of the single-degree-of-freedom suspension model, SI units, per fork leg.

    Build it with :meth:`from_mapping` (validates) rather than the constructor. Each
    field is described in :data:`SYSTEM_KEYS`.

    Examples
    --------
    >>> from suspension_lib import params
    >>> system = params.load("optf").system
    >>> round(system.spring_rate_N_per_m, 3)
    2066.497
    >>> round(system.replace(mass_kg=30.0).mass_kg, 1)
    30.0
    >>> system.replace(mass_kg=-1.0)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    suspension_lib...ParameterError: mass_kg: must be > 0 (got -1)
    """

    mass_kg: float
    spring_rate_N_per_m: float
    seal_friction_N: float
    guide_friction_N: float
    friction_band_m_per_s: float
    laminar_damping_N_s_per_m: float
    quadratic_damping_compression_kg_per_m: float
    quadratic_damping_extension_kg_per_m: float
    hydraulic_stop_damping_kg_per_m: float
    hydraulic_stop_travel_m: float
    air_gas_constant_J: float
    air_volume_m3: float
    air_area_m2: float
    atmospheric_pressure_Pa: float
    max_travel_m: float

    def __post_init__(self) -> None:
        for key, spec in SYSTEM_KEYS.items():
            value = _check_number(key, getattr(self, key))
            object.__setattr__(self, key, value)
            if spec.strict and not value > spec.minimum:
                raise ParameterError(f"{key}: must be > {spec.minimum:g} (got {value:g})")
            if not spec.strict and value < spec.minimum:
                raise ParameterError(f"{key}: must be >= {spec.minimum:g} (got {value:g})")
        swept = self.air_area_m2 * self.max_travel_m
        if self.air_area_m2 > 0 and not self.air_volume_m3 > swept:
            raise ParameterError(
                "air_volume_m3: must exceed air_area_m2 × max_travel_m = "
                f"{swept:.4g} m³, or the air is exhausted before full travel "
                f"(got {self.air_volume_m3:.4g} m³)"
            )

    @classmethod
    def from_mapping(cls, mapping: Mapping[str, Any]) -> SystemParams:
        """Validate a mapping of key → SI value and build the parameters.

        Raises
        ------
        ParameterError
            On an unknown key, a missing key, a non-numeric or non-finite value, or a
            value that breaks its rule. The message names the key.

        Examples
        --------
        >>> from suspension_lib import params
        >>> values = params.load("optf").system.as_dict()
        >>> params.SystemParams.from_mapping(values) == params.load("optf").system
        True
        >>> params.SystemParams.from_mapping({**values, "colour": 1.0})  # doctest: +ELLIPSIS
        Traceback (most recent call last):
            ...
        suspension_lib...ParameterError: colour: unknown parameter key; valid ...
        """
        check_keys(mapping, SYSTEM_KEYS)
        return cls(**{k: mapping[k] for k in SYSTEM_KEYS})

    def replace(self, **changes: float) -> SystemParams:
        """Return a validated copy with some values changed (keys as in :data:`SYSTEM_KEYS`).

        Examples
        --------
        >>> from suspension_lib import params
        >>> system = params.load("optf").system
        >>> system.replace(seal_friction_N=0.0).seal_friction_N
        0.0
        """
        check_keys(changes, SYSTEM_KEYS, complete=False)
        return replace(self, **changes)

    def as_dict(self) -> dict[str, float]:
        """Key → SI value, in the order of :data:`SYSTEM_KEYS`.

        Examples
        --------
        >>> from suspension_lib import params
        >>> list(params.load("optf").system.as_dict())[:3]
        ['mass_kg', 'spring_rate_N_per_m', 'seal_friction_N']
        """
        return asdict(self)

    def as_array(self) -> np.ndarray:
        """Values as a float64 array in the order of :data:`SYSTEM_KEYS` (for compiled code).

        Examples
        --------
        >>> from suspension_lib import params
        >>> a = params.load("optf").system.as_array()
        >>> a.dtype, a.shape
        (dtype('float64'), (15,))
        """
        return np.array([getattr(self, k) for k in SYSTEM_KEYS], dtype=np.float64)

    def as_table(self, n: int) -> np.ndarray:
        """:meth:`as_array` repeated in ``n`` rows: the parameter table of the engine's grids.

        Always a new writable C-contiguous array: the compiled grids are specialized on the
        array type, and a read-only view (``np.broadcast_to`` of one row needs no copy) would
        compile a second copy of a grid for single cases.

        Examples
        --------
        >>> from suspension_lib import params
        >>> t = params.load("optf").system.as_table(1)
        >>> t.shape, t.flags.writeable, t.flags.c_contiguous
        ((1, 15), True, True)
        """
        return np.tile(self.as_array(), (n, 1))


# --- safe evaluation of listing expressions ---------------------------------------------

_BINOPS = {
    ast.Add: operator.add,
    ast.Sub: operator.sub,
    ast.Mult: operator.mul,
    ast.Div: operator.truediv,
    ast.Pow: operator.pow,
}
_FUNCS = {"SQRT": math.sqrt, "ABS": abs}


def evaluate_listing_expression(expression: str | float, names: Mapping[str, float]) -> float:
    """Evaluate a Fortran-style arithmetic expression (``+ - * / **``, SQRT, ABS, names).

    Parameters
    ----------
    expression : str or float
        For example ``".7854*((1.496/12.)**2-(1.260/12.)**2)"``.
    names : mapping
        Values of the listing constants already evaluated.

    Examples
    --------
    >>> from suspension_lib.params import evaluate_listing_expression
    >>> evaluate_listing_expression("12.*11.8", {})
    141.60000000000002
    >>> round(evaluate_listing_expression("SQRT(K/M)", {"K": 141.6, "M": 2.9}), 4)
    6.9877
    """
    if isinstance(expression, int | float):
        return float(expression)

    def ev(node: ast.AST) -> float:
        if isinstance(node, ast.Expression):
            return ev(node.body)
        if isinstance(node, ast.Constant) and isinstance(node.value, int | float):
            return float(node.value)
        if isinstance(node, ast.BinOp) and type(node.op) in _BINOPS:
            return _BINOPS[type(node.op)](ev(node.left), ev(node.right))
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub | ast.UAdd):
            return -ev(node.operand) if isinstance(node.op, ast.USub) else ev(node.operand)
        if isinstance(node, ast.Name):
            if node.id not in names:
                raise ParameterError(f"listing expression {expression!r}: unknown name {node.id}")
            return names[node.id]
        if (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Name)
            and node.func.id in _FUNCS
            and len(node.args) == 1
        ):
            return _FUNCS[node.func.id](ev(node.args[0]))
        raise ParameterError(f"listing expression {expression!r}: unsupported syntax")

    try:
        tree = ast.parse(str(expression).strip(), mode="eval")
    except SyntaxError:
        raise ParameterError(f"listing expression {expression!r}: not an expression") from None
    return ev(tree)


def evaluate_constants(constants: Mapping[str, str]) -> dict[str, float]:
    """Evaluate a listing's named constants, in any order (each may use the others).

    Raises
    ------
    ParameterError
        On an undefined name, a cycle or a malformed expression.

    Examples
    --------
    >>> from suspension_lib.params import evaluate_constants
    >>> evaluate_constants({"B": "2*A", "A": "1.5"})
    {'A': 1.5, 'B': 3.0}
    >>> evaluate_constants({"A": "B+1"})  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    suspension_lib...ParameterError: listing expression 'B+1': unknown name B
    """
    names: dict[str, float] = {}
    pending = dict(constants)
    while pending:
        progress = False
        for cname, expr in list(pending.items()):
            try:
                names[cname] = evaluate_listing_expression(expr, names)
            except ParameterError as exc:
                if "unknown name" not in str(exc):
                    raise
                continue
            del pending[cname]
            progress = True
        if not progress:
            cname, expr = next(iter(pending.items()))
            evaluate_listing_expression(expr, names)  # raises with the missing name
    return names


# --- parameter sets ---------------------------------------------------------------------


@dataclass(frozen=True)
class Provenance:
    """Where a value comes from.

    Attributes
    ----------
    kind : str
        One of :data:`PROVENANCE_KINDS`.
    source : str
        The listing line, thesis table or section, or the reason for an assumption.
    us_expression, us_unit : str or None
        For listing values: the original expression and its US customary unit.
    note : str
        Anything a reader should know (disagreements, OCR doubts).

    Examples
    --------
    >>> from suspension_lib import params
    >>> p = params.load("optf").provenance["mass_kg"]
    >>> p.kind, p.us_expression, p.us_unit
    ('listing', 'M', 'slug')
    """

    kind: str
    source: str
    us_expression: str | None = None
    us_unit: str | None = None
    note: str = ""


@dataclass(frozen=True)
class Alternative:
    """Another published (or assumed) value of a key, kept beside the one the set uses.

    Examples
    --------
    >>> from suspension_lib import params
    >>> alt = params.load("optt").alternatives["mass_kg"][0]
    >>> alt.label, round(alt.value, 2), alt.provenance.kind
    ('text', 28.78, 'listing')
    """

    label: str
    value: float
    provenance: Provenance


@dataclass(frozen=True)
class ParameterSet:
    """A named, validated parameter set with the provenance of every value.

    Use :meth:`load` to read a bundled set by name or a YAML file by path.

    Examples
    --------
    >>> from suspension_lib import params
    >>> optt = params.load("optt")
    >>> optt.name, optt.listing_program
    ('optt', 'OPTT')
    >>> round(optt.system.mass_kg, 3)
    33.312
    >>> round(optt.with_alternative("mass_kg", "text").system.mass_kg, 3)
    28.78
    """

    name: str
    title: str
    description: str
    system: SystemParams
    provenance: dict[str, Provenance]
    alternatives: dict[str, tuple[Alternative, ...]] = field(default_factory=dict)
    used_by: dict[str, str] = field(default_factory=dict)
    listing_program: str | None = None
    listing_constants: dict[str, str] = field(default_factory=dict)
    source_path: str | None = None

    # -- constructors --------------------------------------------------------------------
    @classmethod
    def load(cls, name_or_path: str | Path) -> ParameterSet:
        """Load a bundled set by name (``"optf"``) or a YAML file by path.

        Raises
        ------
        ParameterError
            If the set does not exist or its content is invalid.

        Examples
        --------
        >>> from suspension_lib.params import ParameterSet
        >>> ParameterSet.load("optf").title  # doctest: +ELLIPSIS
        'Frequency-domain listing set (Appendix II, PROGRAM OPTF)'
        """
        path = resolve_set_path(name_or_path)
        try:
            document = load_yaml(read_text_file(path))
        except yaml.YAMLError as exc:
            first = str(exc).splitlines()[0]
            raise ParameterError(f"{path.name}: not valid YAML ({first})") from None
        return cls.from_document(document, source_path=str(path))

    @classmethod
    def from_document(cls, document: Any, source_path: str | None = None) -> ParameterSet:
        """Build a set from the parsed YAML document (see the module docstring).

        Examples
        --------
        >>> from suspension_lib.params import ParameterSet
        >>> ParameterSet.from_document({"name": "empty"})  # doctest: +ELLIPSIS
        Traceback (most recent call last):
            ...
        suspension_lib...ParameterError: parameters: a parameter file needs a ...
        """
        if not isinstance(document, Mapping) or not isinstance(document.get("parameters"), Mapping):
            raise ParameterError("parameters: a parameter file needs a 'parameters' mapping")
        listing = document.get("listing") or {}
        constants = {str(k): str(v) for k, v in (listing.get("constants") or {}).items()}
        names = evaluate_constants(constants)

        values: dict[str, Any] = {}
        provenance: dict[str, Provenance] = {}
        for key, entry in document["parameters"].items():
            if not isinstance(entry, Mapping) or "value" not in entry:
                raise ParameterError(f"{key}: each parameter needs a mapping with a 'value'")
            if key in SYSTEM_KEYS and entry.get("unit") not in (None, SYSTEM_KEYS[key].unit):
                raise ParameterError(
                    f"{key}: unit must be {SYSTEM_KEYS[key].unit!r} (got {entry.get('unit')!r})"
                )
            values[key] = _entry_value(key, entry["value"])
            provenance[key] = _provenance(key, entry)
            _check_listing_value(key, values[key], provenance[key], names)
        system = SystemParams.from_mapping(values)

        alternatives: dict[str, tuple[Alternative, ...]] = {}
        for key, alts in (document.get("alternatives") or {}).items():
            if key not in SYSTEM_KEYS:
                raise ParameterError(f"{key}: alternative for an unknown parameter key")
            items = []
            for alt in alts:
                prov = _provenance(key, alt)
                value = _entry_value(key, alt.get("value"))
                _check_listing_value(key, value, prov, names)
                items.append(Alternative(str(alt["label"]), value, prov))
            alternatives[key] = tuple(items)

        return cls(
            name=str(document.get("name", Path(source_path or "unnamed").stem)),
            title=str(document.get("title", "")),
            description=str(document.get("description", "")).strip(),
            system=system,
            provenance=provenance,
            alternatives=alternatives,
            used_by={str(k): str(v) for k, v in (document.get("used_by") or {}).items()},
            listing_program=listing.get("program"),
            listing_constants=constants,
            source_path=source_path,
        )

    # -- derived sets --------------------------------------------------------------------
    def with_values(
        self, changes: Mapping[str, float], reason: str = "user override"
    ) -> ParameterSet:
        """Return a copy with some values replaced (provenance ``user``), validated.

        Examples
        --------
        >>> from suspension_lib import params
        >>> mine = params.load("optf").with_values({"mass_kg": 30.0}, reason="lighter rider")
        >>> mine.name, mine.system.mass_kg, mine.provenance["mass_kg"].kind
        ('optf+user', 30.0, 'user')
        """
        system = self.system.replace(**dict(changes))
        prov = dict(self.provenance)
        for key in changes:
            prov[key] = Provenance(
                "user", reason, note=f"the set's value was {getattr(self.system, key):g}"
            )
        return replace(self, system=system, provenance=prov, name=f"{self.name}+user")

    def with_alternative(self, key: str, label: str) -> ParameterSet:
        """Return a copy that uses the alternative value ``label`` of ``key``.

        Examples
        --------
        >>> from suspension_lib import params
        >>> optt = params.load("optt")
        >>> [a.label for a in optt.alternatives["mass_kg"]]
        ['text', 'optf']
        >>> optt.with_alternative("mass_kg", "text").name
        'optt[mass_kg=text]'
        >>> optt.with_alternative("mass_kg", "nine")  # doctest: +ELLIPSIS
        Traceback (most recent call last):
            ...
        suspension_lib...ParameterError: mass_kg: no alternative 'nine' (known: ...
        """
        for alt in self.alternatives.get(key, ()):
            if alt.label == label:
                prov = dict(self.provenance)
                prov[key] = alt.provenance
                return replace(
                    self,
                    system=self.system.replace(**{key: alt.value}),
                    provenance=prov,
                    name=f"{self.name}[{key}={label}]",
                )
        known = [a.label for a in self.alternatives.get(key, ())]
        raise ParameterError(f"{key}: no alternative {label!r} (known: {known or 'none'})")

    def listing_value(self, expression: str, us_unit: str) -> float:
        """Evaluate an expression over this set's listing constants and convert it to SI.

        Parameters
        ----------
        expression : str
            For example ``"MRTA/VO"``.
        us_unit : str
            Unit of the result in the listing (a key of :data:`suspension_lib.units.US_TO_SI`).

        Examples
        --------
        >>> from suspension_lib import params
        >>> round(params.load("optf").listing_value("K", "lbf/ft"), 3)
        2066.497
        """
        names = evaluate_constants(self.listing_constants)
        return units.to_si(evaluate_listing_expression(expression, names), us_unit)

    # -- views ---------------------------------------------------------------------------
    def rows(self) -> list[dict[str, Any]]:
        """One row per key: value (SI), unit, provenance kind, source, listing expression.

        Examples
        --------
        >>> from suspension_lib import params
        >>> row = params.load("optf").rows()[0]
        >>> row["key"], row["unit"], row["provenance"], row["listing"]
        ('mass_kg', 'kg', 'listing', 'M [slug]')
        """
        out = []
        for key, spec in SYSTEM_KEYS.items():
            p = self.provenance[key]
            out.append(
                {
                    "key": key,
                    "value": getattr(self.system, key),
                    "unit": spec.unit,
                    "provenance": p.kind,
                    "source": p.source,
                    "listing": f"{p.us_expression} [{p.us_unit}]" if p.us_expression else "",
                    "note": p.note,
                }
            )
        return out

    def to_json_dict(self) -> dict[str, Any]:
        """A JSON-ready description: name, title, values, units and provenance.

        Examples
        --------
        >>> from suspension_lib import params
        >>> d = params.load("optf").to_json_dict()
        >>> d["name"], d["parameters"]["mass_kg"]["unit"]
        ('optf', 'kg')
        """
        return {
            "name": self.name,
            "title": self.title,
            "description": self.description,
            "used_by": self.used_by,
            "listing_program": self.listing_program,
            "parameters": {
                r["key"]: {
                    "value": r["value"],
                    "unit": r["unit"],
                    "provenance": asdict(self.provenance[r["key"]]),
                }
                for r in self.rows()
            },
            "alternatives": {
                k: [
                    {"label": a.label, "value": a.value, "provenance": asdict(a.provenance)}
                    for a in v
                ]
                for k, v in self.alternatives.items()
            },
        }


def _provenance(key: str, entry: Mapping[str, Any]) -> Provenance:
    kind = entry.get("provenance")
    if kind not in PROVENANCE_KINDS:
        raise ParameterError(
            f"{key}: provenance must be one of {', '.join(PROVENANCE_KINDS)} (got {kind!r})"
        )
    us = entry.get("us") or {}
    if kind == "listing" and not us:
        raise ParameterError(f"{key}: a listing value needs its original expression under 'us'")
    return Provenance(
        kind=kind,
        source=str(entry.get("source", "")),
        us_expression=None if not us else str(us.get("expression")),
        us_unit=None if not us else str(us.get("unit")),
        note=str(entry.get("note", "")).strip(),
    )


def _check_listing_value(
    key: str, value: float, prov: Provenance, names: Mapping[str, float]
) -> None:
    """The stored SI value must equal the converted listing expression."""
    if prov.us_expression is None:
        return
    try:
        expected = units.to_si(
            evaluate_listing_expression(prov.us_expression, names), prov.us_unit or ""
        )
    except KeyError as exc:
        raise ParameterError(f"{key}: {exc.args[0]}") from None
    if not math.isclose(value, expected, rel_tol=LISTING_CHECK_RTOL, abs_tol=1e-300):
        raise ParameterError(
            f"{key}: stored SI value {value:.7g} disagrees with the listing expression "
            f"{prov.us_expression} [{prov.us_unit}] = {expected:.7g}; to change a listing "
            f"value, write your own set: suspension params new NAME --from SET "
            f"--set {key}=VALUE --out FILE"
        )


def params_dir() -> Path:
    """Folder of the bundled parameter sets (``data/params``).

    Examples
    --------
    >>> from suspension_lib import params
    >>> params.params_dir().name
    'params'
    """
    return data_dir() / "params"


def list_sets() -> list[str]:
    """Names of the bundled parameter sets, sorted.

    Examples
    --------
    >>> from suspension_lib import params
    >>> params.list_sets()
    ['existing_design', 'optf', 'optt', 'stochastic']
    """
    return sorted(p.stem for p in params_dir().glob("*.yaml"))


def resolve_yaml_path(name_or_path: str | Path, folder: Path, what: str = "parameter set") -> Path:
    """Path of a bundled YAML set (``folder/<name>.yaml``) or of an existing YAML file.

    Raises
    ------
    ParameterError
        ``"<name>: unknown <what>; bundled sets: ..."`` or ``"<path>: parameter file not found"``.

    Examples
    --------
    >>> from suspension_lib import params
    >>> params.resolve_yaml_path("optf", params.params_dir()).name
    'optf.yaml'
    >>> params.resolve_yaml_path("nope", params.params_dir())  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    suspension_lib...ParameterError: nope: unknown parameter set; bundled ...
    """
    candidate = Path(name_or_path)
    if candidate.suffix in (".yaml", ".yml") or candidate.exists() or candidate.is_symlink():
        if candidate.is_dir():
            raise ParameterError(f"{name_or_path}: is a folder, not a parameter file")
        if candidate.exists() and not candidate.is_file():
            raise ParameterError(
                f"{name_or_path}: not a regular file; a parameter file must be a file on disk"
            )
        if not candidate.is_file():
            raise ParameterError(f"{name_or_path}: parameter file not found")
        return candidate
    path = folder / f"{name_or_path}.yaml"
    if not path.is_file():
        bundled = ", ".join(sorted(p.stem for p in folder.glob("*.yaml")))
        raise ParameterError(f"{name_or_path}: unknown {what}; bundled sets: {bundled}")
    return path


def resolve_set_path(name_or_path: str | Path) -> Path:
    """Path of a bundled system set name or of an existing YAML file.

    Examples
    --------
    >>> from suspension_lib import params
    >>> params.resolve_set_path("optt").name
    'optt.yaml'
    """
    return resolve_yaml_path(name_or_path, params_dir())


def load(name_or_path: str | Path) -> ParameterSet:
    """Shorthand for :meth:`ParameterSet.load`.

    Examples
    --------
    >>> from suspension_lib import params
    >>> optf = params.load("optf")
    >>> optf.name, round(optf.system.mass_kg, 4), optf.provenance["mass_kg"].kind
    ('optf', 42.3767, 'listing')
    """
    return ParameterSet.load(name_or_path)


def parse_assignments(
    items: list[str] | tuple[str, ...], keys: Sequence[str] | Mapping[str, Any] = SYSTEM_KEYS
) -> dict[str, float]:
    """Parse ``KEY=VALUE`` strings (the CLI's ``--set``) into SI values.

    Parameters
    ----------
    items : list of str
        ``KEY=VALUE`` strings.
    keys : sequence or mapping of str
        The valid keys (:data:`SYSTEM_KEYS` by default; the damper sets pass theirs).

    Raises
    ------
    ParameterError
        On a malformed item, an unknown key or a non-numeric value.

    Examples
    --------
    >>> from suspension_lib import params
    >>> params.parse_assignments(["mass_kg=28.78", "seal_friction_N = 20"])
    {'mass_kg': 28.78, 'seal_friction_N': 20.0}
    >>> params.parse_assignments(["mass=28.78"])  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    suspension_lib...ParameterError: mass: unknown parameter key; valid keys: ...
    """
    out: dict[str, float] = {}
    for item in items:
        key, sep, text = item.partition("=")
        key = key.strip()
        if not sep or not key:
            raise ParameterError(f"{item}: --set needs KEY=VALUE")
        check_keys({key: None}, keys, complete=False)
        out[key] = parse_number(key, text.strip())
    return out


__all__ = [
    "Alternative",
    "KeySpec",
    "ParameterError",
    "ParameterSet",
    "Provenance",
    "SYSTEM_KEYS",
    "SystemParams",
    "evaluate_listing_expression",
    "list_sets",
    "load",
    "parse_assignments",
    "params_dir",
]
