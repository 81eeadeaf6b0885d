"""Damper parameter sets: field specifications, validation and loading (chapter 3).

Damper parameter files live in ``data/dampers/<name>.yaml`` (not ``data/params``, which holds
system sets). Their layout follows ``data/params``: every value in SI with ``unit``,
``provenance`` (one of :data:`suspension_lib.params.PROVENANCE_KINDS`), ``source`` and
``note``. The damper models (:mod:`suspension_lib.dampers`) subclass :class:`DamperParams`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass, fields, replace
from pathlib import Path
from typing import Any, ClassVar, Self

import yaml

from suspension_lib._resources import data_dir, load_yaml
from suspension_lib.params._input import read_text_file
from suspension_lib.params.sets import (
    PROVENANCE_KINDS,
    ParameterError,
    Provenance,
    check_keys,
    parse_assignments,
    resolve_yaml_path,
)


def spec(unit: str, description: str, minimum: float = 0.0, strict: bool = True) -> dict[str, Any]:
    """Metadata of one damper parameter field (unit, description and its rule).

    Parameters
    ----------
    unit : str
        SI unit of the value.
    description : str
        What the value is, with the equation it enters.
    minimum : float, optional
        Smallest allowed value.
    strict : bool, optional
        ``True`` if the value must be strictly greater than ``minimum``.

    Examples
    --------
    >>> from suspension_lib.params.dampers import spec
    >>> spec("m", "Bore diameter.")
    {'unit': 'm', 'description': 'Bore diameter.', 'minimum': 0.0, 'strict': True}
    """
    return {"unit": unit, "description": description, "minimum": minimum, "strict": strict}


class DamperParams:
    """Mixin for the frozen dataclasses of damper geometry: validation, ``load``, ``replace``.

    Subclasses are frozen dataclasses whose fields carry :func:`spec` metadata. Every value is
    in SI. ``DEFAULT_SET`` names the bundled parameter file used by :meth:`load` without an
    argument.

    Examples
    --------
    >>> from suspension_lib.dampers import ForkDamperParams
    >>> fork = ForkDamperParams.load()
    >>> ForkDamperParams.keys()[:2]
    ('bore_diameter_m', 'rod_diameter_m')
    >>> ForkDamperParams.units()["viscosity_Pa_s"]
    'Pa·s'
    >>> fork.replace(ring_length_m=0.0)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    suspension_lib...ParameterError: ring_length_m: must be > 0 (got 0)
    """

    DEFAULT_SET: ClassVar[str] = ""

    def __post_init__(self) -> None:
        for f in fields(self):  # type: ignore[arg-type]
            value = getattr(self, f.name)
            if isinstance(value, bool) or not isinstance(value, int | float):
                raise ParameterError(f"{f.name}: must be a number (got {value!r})")
            value = float(value)
            if not math.isfinite(value):
                raise ParameterError(f"{f.name}: must be finite (got {value!r})")
            object.__setattr__(self, f.name, value)
            md = f.metadata
            if md.get("strict", True) and not value > md.get("minimum", 0.0):
                raise ParameterError(
                    f"{f.name}: must be > {md.get('minimum', 0.0):g} (got {value:g})"
                )
            if not md.get("strict", True) and value < md.get("minimum", 0.0):
                raise ParameterError(
                    f"{f.name}: must be >= {md.get('minimum', 0.0):g} (got {value:g})"
                )
        self._check()

    def _check(self) -> None:
        """Cross-field rules; overridden by subclasses."""

    # -- construction --------------------------------------------------------------------
    @classmethod
    def keys(cls) -> tuple[str, ...]:
        """The parameter keys, in field order."""
        return tuple(f.name for f in fields(cls))  # type: ignore[arg-type]

    @classmethod
    def units(cls) -> dict[str, str]:
        """Key → SI unit."""
        return {f.name: f.metadata["unit"] for f in fields(cls)}  # type: ignore[arg-type]

    @classmethod
    def from_mapping(cls, mapping: Mapping[str, Any]) -> Self:
        """Validate a mapping key → SI value and build the parameters.

        Raises
        ------
        ParameterError
            On an unknown or missing key or a value that breaks its rule; the message names
            the key.
        """
        keys = cls.keys()
        check_keys(mapping, keys)
        return cls(**{k: mapping[k] for k in keys})

    @classmethod
    def from_yaml(cls, path: str | Path) -> Self:
        """Read a damper parameter file (``data/dampers`` layout) and validate it."""
        return load_damper_set(path, cls).params

    @classmethod
    def load(cls, name_or_path: str | Path | None = None) -> Self:
        """Load a bundled set by name (``"betor_fork"``) or a YAML file by path."""
        return load_damper_set(name_or_path or cls.DEFAULT_SET, cls).params

    def replace(self, **changes: float) -> Self:
        """A validated copy with some values changed."""
        check_keys(changes, self.keys(), complete=False)
        return replace(self, **changes)  # type: ignore[type-var]

    def as_dict(self) -> dict[str, float]:
        """Key → SI value."""
        return asdict(self)  # type: ignore[call-overload]

    def parse_assignments(self, items: list[str] | tuple[str, ...]) -> dict[str, float]:
        """Parse ``KEY=VALUE`` strings (the CLI's ``--set``) into SI values for this class."""
        return parse_assignments(items, self.keys())


@dataclass(frozen=True)
class DamperParameterSet:
    """A damper parameter file: validated parameters plus the provenance of every value.

    Examples
    --------
    >>> from suspension_lib.dampers import ShockParams, load_damper_set
    >>> ds = load_damper_set("works_shock", ShockParams)
    >>> ds.name, type(ds.params).__name__
    ('works_shock', 'ShockParams')
    >>> row = ds.rows()[0]
    >>> row["key"], row["unit"], row["provenance"]
    ('piston_diameter_m', 'm', 'assumed')
    """

    name: str
    title: str
    description: str
    params: Any
    provenance: dict[str, Provenance]
    source_path: str

    def rows(self) -> list[dict[str, Any]]:
        """One row per key: value (SI), unit, provenance kind, source, note."""
        units = self.params.units()
        return [
            {
                "key": k,
                "value": getattr(self.params, k),
                "unit": units[k],
                "provenance": self.provenance[k].kind,
                "source": self.provenance[k].source,
                "note": self.provenance[k].note,
            }
            for k in self.params.keys()
        ]


def dampers_dir() -> Path:
    """Folder of the bundled damper parameter files, ``data/dampers``.

    Examples
    --------
    >>> from suspension_lib.params.dampers import dampers_dir
    >>> dampers_dir().name
    'dampers'
    """
    return data_dir() / "dampers"


def list_damper_sets() -> list[str]:
    """Names of the bundled damper parameter files, sorted.

    Examples
    --------
    >>> from suspension_lib.params.dampers import list_damper_sets
    >>> list_damper_sets()
    ['betor_fork', 'betor_fork_physical', 'works_shock', 'works_shock_physical']
    """
    return sorted(p.stem for p in dampers_dir().glob("*.yaml"))


def resolve_damper_path(name_or_path: str | Path) -> Path:
    """Path of a bundled damper set name or of an existing YAML file.

    Raises
    ------
    ParameterError
        If neither exists.

    Examples
    --------
    >>> from suspension_lib.params.dampers import resolve_damper_path
    >>> resolve_damper_path("betor_fork").name
    'betor_fork.yaml'
    >>> resolve_damper_path("no_fork")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    suspension_lib...ParameterError: no_fork: unknown damper parameter set; ...
    """
    return resolve_yaml_path(name_or_path, dampers_dir(), "damper parameter set")


def load_damper_set(name_or_path: str | Path, cls: type) -> DamperParameterSet:
    """Load and validate a damper parameter file into ``cls`` with its provenance.

    Parameters
    ----------
    name_or_path : str or Path
        Bundled name (``data/dampers/<name>.yaml``) or a file path.
    cls : type
        :class:`~.fork.ForkDamperParams` or :class:`~.shock.ShockParams`.

    Raises
    ------
    ParameterError
        On a missing file, invalid YAML, a wrong unit, a bad provenance kind or a bad value.

    Examples
    --------
    >>> from suspension_lib.dampers import ForkDamperParams, load_damper_set
    >>> ds = load_damper_set("betor_fork", ForkDamperParams)
    >>> ds.title
    '35 mm Betor front fork leg, damper force model of §2.2.1 (Table 3.1)'
    >>> ds.provenance["reynolds_critical"].kind
    'calibrated'
    """
    path = resolve_damper_path(name_or_path)
    try:
        document = load_yaml(read_text_file(path))
    except yaml.YAMLError as exc:
        raise ParameterError(f"{path.name}: not valid YAML ({str(exc).splitlines()[0]})") from None
    if not isinstance(document, Mapping) or not isinstance(document.get("parameters"), Mapping):
        raise ParameterError("parameters: a parameter file needs a 'parameters' mapping")
    units = cls.units()
    values: dict[str, Any] = {}
    provenance: dict[str, Provenance] = {}
    for key, entry in document["parameters"].items():
        if not isinstance(entry, Mapping) or "value" not in entry:
            raise ParameterError(f"{key}: each parameter needs a mapping with a 'value'")
        if key in units and entry.get("unit") not in (None, units[key]):
            raise ParameterError(f"{key}: unit must be {units[key]!r} (got {entry.get('unit')!r})")
        kind = entry.get("provenance")
        if kind not in PROVENANCE_KINDS:
            raise ParameterError(
                f"{key}: provenance must be one of {', '.join(PROVENANCE_KINDS)} (got {kind!r})"
            )
        values[key] = entry["value"]
        provenance[key] = Provenance(
            kind=kind, source=str(entry.get("source", "")), note=str(entry.get("note", "")).strip()
        )
    params = cls.from_mapping(values)
    return DamperParameterSet(
        name=str(document.get("name", path.stem)),
        title=str(document.get("title", "")),
        description=str(document.get("description", "")).strip(),
        params=params,
        provenance=provenance,
        source_path=str(path),
    )
