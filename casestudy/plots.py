"""Figures of a truck ATC run as PNG (matplotlib, Agg): seed 002 Figures 16-17, 19, 20 and convergence."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from casestudy.result import CaseResult


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    _plt().close(fig)
    return path


def schedule_figure(schedule: str, path: Path) -> Path:
    """Figures 16-17: desired speed vs time, and road elevation and grade vs distance."""
    from models.vehicle import load_schedule
    from models.vehicle.schedule import MPH_TO_M_S

    plt = _plt()
    s = load_schedule(schedule)
    fig, ax = plt.subplots(3, 1, figsize=(8, 8))
    ax[0].plot(s.time_s, s.speed_m_s / MPH_TO_M_S)
    ax[0].set(xlabel="time [s]", ylabel="desired speed [mph]", title=f"Drive schedule ({s.name})")
    x = np.asarray(s.profile_distance_m)
    ax[1].plot(x / 1e3, s.elevation_m)
    ax[1].set(xlabel="distance [km]", ylabel="elevation [m]", title="Road profile")
    ax[2].plot(x / 1e3, 100.0 * np.asarray(s.grade))
    ax[2].set(xlabel="distance [km]", ylabel="grade [%]")
    return _save(fig, path)


def attributes_figure(results: Sequence[CaseResult], path: Path) -> Path:
    """Figure 19: attributes normalised by their targets, one bar group per battery type."""
    plt = _plt()
    names = ["fuel_economy_mpg", "absorbed_power_w", "speed_degradation_pct", "max_speed_grade_2pct_gcvw_mph"]
    labels = [
        "fuel economy\n(>= 1)",
        "absorbed power\n(<= 1)",
        "speed degradation\n(<= 1)",
        "2 % grade speed\n(>= 1)",
    ]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    width = 0.8 / max(len(results), 1)
    for i, r in enumerate(results):
        rows = {row.name: row for row in r.table3}
        vals = [rows[n].normalised or 0.0 for n in names]
        ax.bar(np.arange(len(names)) + i * width, vals, width, label=r.spec.battery)
    ax.axhline(1.0, color="k", lw=1)
    ax.set_xticks(np.arange(len(names)) + 0.4 - width / 2, labels)
    ax.set(ylabel="attribute / target", title="Normalised vehicle attributes (Figure 19)")
    ax.legend()
    return _save(fig, path)


def engine_match_figure(result: CaseResult, path: Path) -> Path:
    """Figure 20: cascaded (vehicle, surrogate) vs matched (engine model) torque map and fuelling curve."""
    plt = _plt()
    m = result.engine_maps
    rpm, fr = np.asarray(m.speed_rpm), np.asarray(m.fraction)
    vt, et = np.asarray(m.vehicle_torque_nm), np.asarray(m.engine_torque_nm)
    vf, ef = np.asarray(m.vehicle_max_fuel_mg_per_stroke), np.asarray(m.engine_max_fuel_mg_per_stroke)
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.5))
    for a, fuel, t, title in ((ax[0], vf, vt, "vehicle level (RBF)"), (ax[1], ef, et, "engine level (0-D)")):
        f = fuel[:, None] * fr[None, :]
        w = np.broadcast_to(rpm[:, None], f.shape)
        cs = a.contourf(w, f, t, levels=15)
        a.plot(rpm, fuel, "k-", lw=1.5)
        fig.colorbar(cs, ax=a, label="torque [N m]")
        a.set(
            xlabel="speed [rpm]",
            ylabel="fuelling [mg/stroke]",
            title=f"{title}, battery {result.spec.battery}",
        )
    ax[2].plot(rpm, vf, "*", label="vehicle level")
    ax[2].plot(rpm, ef, ".", label="engine level")
    ax[2].set(
        xlabel="speed [rpm]",
        ylabel="max fuelling [mg/stroke]",
        title=f"fuelling curves (timing {result.injection_timing_deg:.0f} deg)",
    )
    ax[2].legend()
    return _save(fig, path)


def convergence_figure(results: Sequence[CaseResult], path: Path) -> Path:
    """Relative inconsistency per link and objective per ATC iteration."""
    plt = _plt()
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    for r in results:
        it = [h.iteration for h in r.history]
        for link in r.history[0].inconsistency if r.history else []:
            ax[0].semilogy(
                it,
                [max(h.inconsistency[link], 1e-12) for h in r.history],
                "o-",
                label=f"{r.spec.battery}: {link}",
            )
        ax[1].semilogy(it, [max(h.objective, 1e-12) for h in r.history], "o-", label=r.spec.battery)
    if results:
        ax[0].axhline(results[0].spec.tol, color="k", ls="--", lw=1, label="tolerance")
    ax[0].set(xlabel="ATC iteration", ylabel="relative inconsistency", title="Consistency")
    ax[1].set(xlabel="ATC iteration", ylabel="vehicle objective", title="Objective")
    ax[0].legend(fontsize=7)
    ax[1].legend(fontsize=7)
    return _save(fig, path)


def write_plots(results: CaseResult | Sequence[CaseResult], directory: str | Path) -> list[Path]:
    """Write every figure of one run (or a study of runs) into `directory`; returns the paths."""
    results = [results] if isinstance(results, CaseResult) else list(results)
    if not results:
        raise ValueError("results: need at least one CaseResult")
    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    paths = [
        schedule_figure(results[0].spec.schedule, out / "schedule_road.png"),
        attributes_figure(results, out / "attributes.png"),
        convergence_figure(results, out / "convergence.png"),
    ]
    for r in results:
        paths.append(engine_match_figure(r, out / f"engine_match_{r.spec.battery}.png"))
    return paths
