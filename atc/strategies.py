"""Coordination strategies, chosen by name, as parameterisations of one penalty-update loop.

All three use the relaxation phi(c) = v.c + ||w o c||^2 on every link c = (parent copy - child value) and
sweep the hierarchy top-down (siblings of a level together), the children's values passing up for the next
sweep. They differ in the loop and the update:

- ``epsilon``: Kokkolaras et al. (2004), eqs. (1)-(3): v = 0, fixed weights; the nested loop repeats
  sweeps until the designs stop changing (inner loop), then stops when the largest relative inconsistency
  is below `tol` (default 1 %, the paper's). If it is not, the weights are multiplied by `beta` and the
  nested loop starts again (beta = 1 gives the paper's fixed-weight process, which stops as "stalled").
- ``al-admm``: Tosserams, Etman, Papalambros and Rooda (2006), SMO 31:176-189, alternating direction method
  of multipliers: one sweep per outer iteration, then v <- v + 2 w o w o c and w_i <- beta w_i on the
  components whose |c_i| did not drop below gamma |c_i| of the previous iteration.
- ``quadratic-penalty``: v = 0, one sweep per outer iteration, w_i <- beta w_i where |c_i| did not drop
  by gamma (penalty continuation, for comparison).

Outer convergence (al-admm, quadratic-penalty): largest relative inconsistency below `tol` and relative
change of the objective between iterations below `tol`.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np

from atc.subproblem import LinkPenalty


@dataclass(frozen=True)
class Strategy:
    """Options of a coordination strategy (see the module docstring for their meaning)."""

    name: str
    tol: float
    weight: float = 1.0
    beta: float = 1.0
    gamma: float = 0.25
    multipliers: bool = False
    nested: bool = False
    inner_tol: float = 1e-4
    max_inner: int = 20
    max_weight: float = 1e3
    max_iter: int = 200
    dual_tol: float = 1e-3

    def __post_init__(self) -> None:
        rules = {  # option: (holds, the rule as the error message states it)
            "tol": (self.tol > 0, "> 0"),
            "weight": (self.weight > 0, "> 0"),
            "beta": (self.beta >= 1.0, ">= 1"),
            "gamma": (0.0 < self.gamma <= 1.0, "in (0, 1]"),
            "inner_tol": (self.inner_tol > 0, "> 0"),
            "max_inner": (self.max_inner >= 1, ">= 1"),
            "max_weight": (self.max_weight >= self.weight, ">= weight"),
            "max_iter": (self.max_iter >= 1, ">= 1"),
            "dual_tol": (self.dual_tol > 0, "> 0"),
        }
        for key, (ok, rule) in rules.items():
            if not ok:
                raise ValueError(
                    f"strategy {self.name!r}: option {key!r} must be {rule}, got {getattr(self, key)!r}"
                )

    def initial_penalty(self, scale: np.ndarray) -> LinkPenalty:
        """Zero multipliers and uniform weights on a link whose components have magnitudes `scale`."""
        size = scale.size
        return LinkPenalty(v=np.zeros(size), w=np.full(size, float(self.weight)), s=np.asarray(scale, float))

    def update(self, pen: LinkPenalty, c: np.ndarray, c_prev: np.ndarray | None) -> LinkPenalty:
        """Multiplier and weight update of one link after an outer iteration (c unscaled)."""
        v = pen.v + 2.0 * pen.w * pen.w * pen.scaled(c) if self.multipliers else pen.v
        w = pen.w
        if self.beta > 1.0:
            # nested (epsilon): all weights grow after an inner loop; else where |c| did not drop by gamma
            if self.nested or c_prev is None:
                grow = np.ones(c.size, dtype=bool)
            else:
                grow = np.abs(c) > self.gamma * np.abs(c_prev)
            w = np.where(grow, np.minimum(pen.w * self.beta, self.max_weight), pen.w)
        return LinkPenalty(v=v, w=w, s=pen.s)


_DEFAULTS: dict[str, Strategy] = {
    "epsilon": Strategy(
        name="epsilon",
        tol=0.01,
        weight=1.0,
        beta=4.0,
        nested=True,
        inner_tol=1e-4,
        max_inner=30,
        max_iter=300,
    ),
    "al-admm": Strategy(name="al-admm", tol=1e-5, weight=2.0, beta=1.1, gamma=0.9, multipliers=True),
    "quadratic-penalty": Strategy(
        name="quadratic-penalty", tol=1e-4, weight=4.0, beta=1.2, gamma=0.9, max_iter=100
    ),
}

STRATEGIES = tuple(_DEFAULTS)


def make_strategy(name: str, **options: float) -> Strategy:
    """The strategy `name` with its defaults overridden by `options`; ValueError for unknown names."""
    if name not in _DEFAULTS:
        raise ValueError(f"strategy must be one of {list(_DEFAULTS)}, got {name!r}")
    allowed = {f.name for f in fields(Strategy)} - {"name", "multipliers", "nested"}
    unknown = set(options) - allowed
    if unknown:
        raise ValueError(f"strategy {name!r}: unknown options {sorted(unknown)}; allowed: {sorted(allowed)}")
    return replace(_DEFAULTS[name], **options)
