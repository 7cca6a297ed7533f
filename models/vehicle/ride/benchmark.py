"""Timing and agreement figures of the ride model (`python bench/ride.py`, `truck-atc bench ride`).

Goal (issue 7): <= 3 ms per `ride_response` on the 2150 s schedule, and agreement within 2 % on absorbed
power with a fine-step solve_ivp integration. Prints median / min / max over `n` runs (wall clock and process
CPU time) of each path, the attributes at GVW and GCVW, and how far the seeded realisations (exact time path)
scatter around the spectral expected value.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from models.vehicle.benchmark import time_runs


def _schedule():
    """The vehicle package's 2150 s reconstruction (reference speeds, trapezoid distance)."""
    try:
        from models.vehicle.paper_schedules import build_2150s

        sch = build_2150s()
        t, v = sch.time_s, sch.speed_m_s
        s = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])
        return "models.vehicle paper_2150s", t, v, s, sch.section_edges_m, sch.section_roughness_class
    except ImportError:  # pragma: no cover - the vehicle package is part of the project
        from models.vehicle.ride.example import example_run

        return ("ride example_run", *example_run())


def run(n: int = 50, seeds: int = 8, reference: bool = False) -> dict:
    """Print the figures and return them."""
    from models.vehicle.ride import PAPER_TABLE4_NIMH_SUSPENSION, ride_response, truck_ride_parameters

    if n < 20:
        raise ValueError("n: must be >= 20 runs for a median")
    name, t, v, s, edges, classes = _schedule()
    susp = PAPER_TABLE4_NIMH_SUSPENSION
    print(f"ride benchmark: schedule {name}, {t[-1]:.0f} s, {s[-1] / 1e3:.2f} km, {t.size} steps, "
          f"classes {''.join(classes)}; suspension = seed 002 Table 4 NiMH (per wheel)")
    out: dict = {}
    params = {load: truck_ride_parameters(load) for load in ("gvw", "gcvw")}
    for p in params.values():
        ride_response(t, v, s, edges, classes, p, susp, method="time")  # numba cache, road cache
        ride_response(t, v, s, edges, classes, p, susp, mode="nonlinear")
    gcvw = params["gcvw"]
    cases = {
        "spectral (default), GCVW": (lambda: ride_response(t, v, s, edges, classes, gcvw, susp), n),
        "time (exact discretisation, dt 0.01 s), GCVW": (
            lambda: ride_response(t, v, s, edges, classes, gcvw, susp, method="time"), max(3, n // 10)),
        "nonlinear (RK4 dt 0.002 s, lift-off), GCVW": (
            lambda: ride_response(t, v, s, edges, classes, gcvw, susp, mode="nonlinear"), 3),
    }
    print(f"{'path':48s} {'runs':>4s} {'wall median/min/max ms':>26s} {'cpu median/min/max ms':>26s}")
    for label, (fn, runs) in cases.items():
        wall, cpu = time_runs(fn, runs)
        out[label] = {"wall_ms": float(np.median(wall)), "cpu_ms": float(np.median(cpu))}
        print(f"{label:48s} {runs:4d} {np.median(wall):8.2f} {wall.min():8.2f} {wall.max():8.2f} "
              f"{np.median(cpu):8.2f} {cpu.min():8.2f} {cpu.max():8.2f}")
    print(f"{'load':5s} {'P spectral W':>13s} {'P time W':>9s} {'P nonlin W':>10s} {'lift-off':>8s} "
          f"{'a_wz m/s2':>9s} {'heave Hz':>8s} {'pitch Hz':>8s}")
    for load, p in params.items():
        r = ride_response(t, v, s, edges, classes, p, susp)
        rt = ride_response(t, v, s, edges, classes, p, susp, method="time")
        rn = ride_response(t, v, s, edges, classes, p, susp, mode="nonlinear")
        out[load] = {"spectral_w": r.absorbed_power_w, "time_w": rt.absorbed_power_w,
                     "nonlinear_w": rn.absorbed_power_w, "awz": r.iso2631_awz_m_s2}
        print(f"{load:5s} {r.absorbed_power_w:13.4f} {rt.absorbed_power_w:9.4f} {rn.absorbed_power_w:10.4f} "
              f"{rn.lift_off_fraction:8.4f} {r.iso2631_awz_m_s2:9.4f} {r.heave_frequency_hz:8.3f} "
              f"{r.pitch_frequency_hz:8.3f}")
    for load, p in params.items():
        spectral = ride_response(t, v, s, edges, classes, p, susp)
        seeded = [ride_response(t, v, s, edges, classes, p, susp, seed=k, method="time").absorbed_power_w
                  for k in range(seeds)]
        dev = np.array(seeded) / spectral.absorbed_power_w - 1.0
        out[f"scatter_{load}"] = dev
        print(f"{load}: seeded realisations (time path, seeds 0..{seeds - 1}) vs spectral expected value: "
              f"mean {100 * dev.mean():+.2f} %, std {100 * dev.std():.2f} %, "
              f"max |{100 * np.abs(dev).max():.2f}| %")
    if reference:
        _reference_window(params["gcvw"], susp, out)
    return out


def _reference_window(params, susp, out: dict) -> None:
    """solve_ivp reference (tests/ride/reference.py) vs the time path on a 10 s run (needs the repo root)."""
    from models.vehicle.ride import ride_response, road_for_run
    from tests.ride.reference import reference_metrics

    t = np.arange(0.0, 10.25, 0.5)
    v = np.interp(t, [0.0, 10.0], [6.0, 9.0])
    s = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])
    edges, classes = [0.0, 40.0, np.inf], ["D", "C"]
    road = road_for_run(edges, classes, 11, s, params)
    t0 = time.perf_counter()
    ref, _ = reference_metrics(t, v, s, road, params, susp, max_step_s=5e-3)
    t_ref = time.perf_counter() - t0
    for dt in (0.01, 0.002):
        fast = ride_response(t, v, s, edges, classes, params, susp, seed=11, method="time", dt_s=dt)
        print(f"10 s window, time path dt {dt} s vs solve_ivp (RK45, max_step 5 ms, {t_ref:.0f} s): "
              f"{fast.absorbed_power_w:.5f} vs {ref:.5f} W "
              f"({100 * (fast.absorbed_power_w / ref - 1):+.3f} %)")
    out["reference_10s_w"] = ref


def register_bench(suites: argparse._SubParsersAction) -> None:
    """`truck-atc bench ride [-n N] [--seeds K]`."""
    parser = suites.add_parser("ride", help="ride model: time per ride_response and agreement figures")
    parser.add_argument("-n", type=int, default=50, help="runs of the spectral path (>= 20)")
    parser.add_argument("--seeds", type=int, default=8, help="road realisations for the scatter figure")
    parser.set_defaults(func=lambda args: run(args.n, args.seeds) and 0)
