"""The report's airplane: NACA Report 560, "Characteristics of typical airplane", eqs. (30)-(31).

Reads ``data/airplane_1600lb.yaml`` (with :func:`yaml.safe_load`) and checks every field,
so that a bad file fails with a message naming the file, the field and what was expected.

Public API
----------
load_airplane
    Read and check the YAML; returns an :class:`Airplane`.
Airplane.derivatives
    The lateral stability derivatives at one of the tabulated speeds.
Airplane.control_accelerations
    The rolling and yawing accelerations ``(L0, N0)`` of a control moment, eq. (31).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

__all__ = [
    "DEFAULT_AIRPLANE_PATH",
    "Airplane",
    "AirplaneDataError",
    "BankSpecification",
    "ExampleII",
    "LateralDerivatives",
    "load_airplane",
]

DEFAULT_AIRPLANE_PATH = Path(__file__).resolve().parents[2] / "data" / "airplane_1600lb.yaml"


class AirplaneDataError(ValueError):
    """The airplane YAML is missing a field, has a wrong value, or does not parse."""


@dataclass(frozen=True)
class LateralDerivatives:
    """Lateral stability derivatives per unit inertia, as in eq. (30).

    ``dp/dt = v L_v + p L_p + r L_r + L0`` and ``dr/dt = v N_v + p N_p + r N_r + N0``.
    The v-derivatives ``L_v`` and ``N_v`` are per ft/s (the report tabulates ``U0 L_v`` and
    ``U0 N_v``); the others are per rad/s. ``U0`` is in ft/s.
    """

    U0: float
    L_v: float
    L_p: float
    L_r: float
    N_v: float
    N_p: float
    N_r: float
    C_L: float = math.nan
    flaps_down: bool = False


@dataclass(frozen=True)
class BankSpecification:
    """A bank-angle constraint ``phi = constant + sum_k A_k cos(n_k t)``, eqs. (27), (47).

    ``cosine_terms`` is a tuple of ``(amplitude_rad, frequency_rad_per_s)`` pairs.
    """

    constant: float
    cosine_terms: tuple[tuple[float, float], ...]
    maximum_bank_deg: float
    duration: float


@dataclass(frozen=True)
class ExampleII:
    """Condition of Example II, the 2-control turn: eqs. (47) and (54)."""

    U0: float
    C_L: float
    N_r: float
    N_v: float
    N_p: float
    bank: BankSpecification


@dataclass(frozen=True)
class Airplane:
    """The 1,600-lb airplane of the report, checked on loading (see :func:`load_airplane`).

    Lengths in ft, areas in ft², weight in lb, inertias in slug ft², density in slug/ft³.
    """

    source: Path
    name: str
    type: str
    gross_weight: float
    wing_span: float
    wing_area: float
    aspect_ratio: float
    dihedral_deg: float
    mk_x2: float
    mk_z2: float
    g: float
    air_density: float
    table: tuple[LateralDerivatives, ...]
    example_i: dict[str, float]
    example_ii: ExampleII
    printed: dict[str, Any]

    @property
    def tabulated_speeds(self) -> tuple[float, ...]:
        """The speeds U0 (ft/s) at which the report tabulates the derivatives."""
        return tuple(row.U0 for row in self.table)

    def derivatives(self, U0: float) -> LateralDerivatives:
        """The lateral derivatives at a tabulated speed (the report's derivative table).

        Parameters
        ----------
        U0 : float
            Flight speed in ft/s; one of :attr:`tabulated_speeds` (150, 88.5, 66).

        Raises
        ------
        ValueError
            If ``U0`` is not a tabulated speed; the message lists the tabulated ones.
        """
        for row in self.table:
            if math.isclose(row.U0, float(U0), rel_tol=0, abs_tol=1e-9):
                return row
        listed = ", ".join(f"{speed:g}" for speed in self.tabulated_speeds)
        raise ValueError(
            f"U0 = {U0!r} ft/s is not a tabulated speed of {self.source.name}; "
            f"the derivative table has U0 = {listed} ft/s"
        )

    def dynamic_pressure(self, U0: float) -> float:
        """q = ½ ρ U0² in lb/ft², with the density of the data file."""
        return 0.5 * self.air_density * U0**2

    def control_accelerations(self, C_l: float, C_n: float, U0: float) -> tuple[float, float]:
        """Rolling and yawing accelerations of a control moment, eq. (31).

        .. math:: L_0 = \\frac{C_l q S b}{m k_x^2}, \\qquad N_0 = \\frac{C_n q S b}{m k_z^2}

        Parameters
        ----------
        C_l, C_n : float
            Rolling- and yawing-moment coefficients.
        U0 : float
            Flight speed in ft/s (any positive speed; the density is the file's).

        Returns
        -------
        (L0, N0) : tuple of float
            In rad/s². At Example I (C_l = 0.04, C_n = -0.01, U0 = 88.5) this is
            (1.676, -0.2998); the report prints (1.68, -0.301) in (36).
        """
        for name, value in (("C_l", C_l), ("C_n", C_n), ("U0", U0)):
            if not _is_finite_number(value):
                raise ValueError(f"control_accelerations: {name} must be a finite number, got {value!r}")
        if U0 <= 0:
            raise ValueError(f"control_accelerations: U0 must be a positive speed in ft/s, got {U0!r}")
        moment_per_coefficient = self.dynamic_pressure(U0) * self.wing_area * self.wing_span
        return C_l * moment_per_coefficient / self.mk_x2, C_n * moment_per_coefficient / self.mk_z2


def load_airplane(path: str | Path | None = None) -> Airplane:
    """Read and check the airplane data file (the report's "Characteristics of typical airplane").

    Parameters
    ----------
    path : str or Path, optional
        A YAML file in the form of ``data/airplane_1600lb.yaml``; ``None`` means that file.

    Returns
    -------
    Airplane

    Raises
    ------
    AirplaneDataError
        (a ``ValueError``) if the file is empty, does not parse, or a field is missing, not a
        number, or out of range; the message names the file and the field.
    FileNotFoundError
        If the file does not exist.
    """
    source = Path(path) if path is not None else DEFAULT_AIRPLANE_PATH
    text = source.read_text(encoding="utf-8")
    try:
        document = yaml.safe_load(text)
    except yaml.YAMLError as error:
        raise AirplaneDataError(f"{source}: not valid YAML ({error})") from error
    if document is None:
        raise AirplaneDataError(f"{source}: the file is empty; expected the airplane's data")
    reader = _Reader(source)
    return reader.airplane(document)


def _is_finite_number(value: object) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


class _Reader:
    """Checks fields of the parsed YAML, naming file and field in every error."""

    def __init__(self, source: Path):
        self.source = source

    def fail(self, field: str, expected: str, got: object) -> AirplaneDataError:
        return AirplaneDataError(f"{self.source}: field '{field}': expected {expected}, got {got!r}")

    def mapping(self, node: object, field: str) -> dict:
        if not isinstance(node, dict):
            raise self.fail(field, "a mapping", node)
        return node

    def child(self, node: dict, key: str, field: str) -> object:
        if key not in node:
            raise AirplaneDataError(f"{self.source}: field '{field}.{key}' is missing")
        return node[key]

    def text(self, node: dict, key: str, field: str) -> str:
        value = self.child(node, key, field)
        if not isinstance(value, str) or not value.strip():
            raise self.fail(f"{field}.{key}", "a non-empty string", value)
        return value

    def plain_number(self, node: dict, key: str, field: str) -> float:
        value = self.child(node, key, field)
        if not _is_finite_number(value):
            raise self.fail(f"{field}.{key}", "a finite number", value)
        return float(value)

    def quantity(self, node: dict, key: str, field: str, sign: str = "any") -> float:
        """A ``{value: number, unit: text}`` field; ``sign`` is 'any', 'positive' or 'negative'."""
        name = f"{field}.{key}"
        entry = self.mapping(self.child(node, key, field), name)
        value = self.plain_number(entry, "value", name)
        self.text(entry, "unit", name)
        if sign == "positive" and not value > 0:
            raise self.fail(f"{name}.value", "a positive number", value)
        if sign == "negative" and not value < 0:
            raise self.fail(f"{name}.value", "a negative number (a damping derivative)", value)
        return value

    def airplane(self, document: object) -> Airplane:
        root = self.mapping(document, "<top level>")
        plane = self.mapping(self.child(root, "airplane", "<top level>"), "airplane")
        positive = {
            key: self.quantity(plane, key, "airplane", "positive")
            for key in ("gross_weight", "wing_span", "wing_area", "aspect_ratio", "mk_x2", "mk_z2",
                        "g", "air_density")
        }
        rows = self.child(root, "stability_derivatives", "<top level>")
        if not isinstance(rows, list) or not rows:
            raise self.fail("stability_derivatives", "a non-empty list of flight conditions", rows)
        printed = self.mapping(self.child(root, "printed_results", "<top level>"), "printed_results")
        return Airplane(
            source=self.source,
            name=self.text(plane, "name", "airplane"),
            type=self.text(plane, "type", "airplane"),
            dihedral_deg=self.quantity(plane, "dihedral", "airplane"),
            table=tuple(self.derivative_row(row, f"stability_derivatives[{i}]")
                        for i, row in enumerate(rows)),
            example_i=self.example_i(root),
            example_ii=self.example_ii(root),
            printed=printed,
            **positive,
        )

    def derivative_row(self, node: object, field: str) -> LateralDerivatives:
        row = self.mapping(node, field)
        U0 = self.quantity(row, "U0", field, "positive")
        flaps = self.child(row, "flaps_down", field)
        if not isinstance(flaps, bool):
            raise self.fail(f"{field}.flaps_down", "true or false", flaps)
        return LateralDerivatives(
            U0=U0,
            C_L=self.quantity(row, "C_L", field, "positive"),
            flaps_down=flaps,
            L_v=self.quantity(row, "U0_L_v", field) / U0,
            L_p=self.quantity(row, "L_p", field, "negative"),
            L_r=self.quantity(row, "L_r", field),
            N_v=self.quantity(row, "U0_N_v", field) / U0,
            N_p=self.quantity(row, "N_p", field),
            N_r=self.quantity(row, "N_r", field, "negative"),
        )

    def example_i(self, root: dict) -> dict[str, float]:
        node = self.mapping(self.child(root, "example_I", "<top level>"), "example_I")
        return {
            "U0": self.quantity(node, "U0", "example_I", "positive"),
            "C_L": self.quantity(node, "C_L", "example_I", "positive"),
            "C_l": self.quantity(node, "C_l", "example_I"),
            "C_n": self.quantity(node, "C_n", "example_I"),
        }

    def example_ii(self, root: dict) -> ExampleII:
        node = self.mapping(self.child(root, "example_II", "<top level>"), "example_II")
        U0 = self.quantity(node, "U0", "example_II", "positive")
        return ExampleII(
            U0=U0,
            C_L=self.quantity(node, "C_L", "example_II", "positive"),
            N_r=self.quantity(node, "N_r", "example_II", "negative"),
            N_v=self.quantity(node, "U0_N_v", "example_II") / U0,
            N_p=self.quantity(node, "N_p", "example_II"),
            bank=self.bank(node),
        )

    def bank(self, example: dict) -> BankSpecification:
        field = "example_II.bank_specification"
        node = self.mapping(self.child(example, "bank_specification", "example_II"), field)
        terms = self.child(node, "cosine_terms", field)
        if not isinstance(terms, list) or not terms:
            raise self.fail(f"{field}.cosine_terms", "a non-empty list of {amplitude, frequency}", terms)
        pairs = []
        for i, term in enumerate(terms):
            name = f"{field}.cosine_terms[{i}]"
            term = self.mapping(term, name)
            pairs.append((self.quantity(term, "amplitude", name),
                          self.quantity(term, "frequency", name, "positive")))
        return BankSpecification(
            constant=self.quantity(node, "constant", field),
            cosine_terms=tuple(pairs),
            maximum_bank_deg=self.quantity(node, "maximum_bank", field, "positive"),
            duration=self.quantity(node, "duration", field, "positive"),
        )
