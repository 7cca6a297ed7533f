"""Quasi-static (backward-facing) drive-cycle simulation of the series hybrid (seed 000, sec. 2.1).

The schedule is followed by construction: over each step the mean speed v = (v_k + v_k+1)/2 and the
acceleration (v_k+1 - v_k)/h give the tractive force (effective mass x acceleration + road loads); the
powertrain is inverted with static component models: tyre slip -> wheel speed, motor torque within its
envelope (no torque lag), electrical power, power management (the same eqs. 4-5), PGU output = its command
(no lag), the motors limited by PGU + battery power and regeneration by the battery's charge acceptance. A
limit that keeps the truck from delivering the force does not slow it down: the shortfall is reported per
step (`missed_force_n`) and the speed stays on the schedule; `hybrid_shadow` / `table_shadow` turn the misses
into the speed deficit a truck driving flat out behind the schedule would have. The same energy books as the
forward loop.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from models.vehicle import _numba_cache  # noqa: F401  (drops stale kernel caches first)
from models.vehicle.battery import battery_step, max_charge_power, max_discharge_power
from models.vehicle.interp import interp_uniform
from models.vehicle.longitudinal import N_WHEELS, road_loads, wheel_share, wheel_speed
from models.vehicle.motor import motor_electric_power, motor_max_torque
from models.vehicle.power_management import MODE_BRAKING, power_split
from models.vehicle.simulate import N_ENERGY, book_step, bus_balance, bus_limit, pgu_engine

MISSED_FORCE_THRESHOLD_N = 10.0  # a step counts as missed when the shortfall exceeds this


@njit(cache=True, error_model="numpy")
def qs_kernel(
    dt,
    vref,
    grade_dx,
    grade_sin,
    grade_cos,
    m_total,
    m_drive,
    m_eff,
    r,
    crr,
    cda_half,
    c_b,
    brake_c,
    brake_v,
    grav,
    inv_ratio,
    inv_slip,
    peak_ratio,
    m_loss,
    m_env,
    m_par,
    gear,
    b_tab,
    b_par,
    soc0,
    soc_min,
    soc_max,
    alpha,
    pgu_p,
    pgu_w,
    pgu_f,
    eta_g,
    j_pgu,
    lhv,
):
    """Backward pass over the schedule grid; returns the forward kernel's traces plus the missed force."""
    n = vref.size - 1
    x_out = np.empty(n + 1)
    soc_out = np.empty(n + 1)
    ppgu_out = np.zeros(n + 1)
    pbat_out = np.zeros(n + 1)
    fuel_out = np.zeros(n + 1)
    mode_out = np.empty(n + 1, dtype=np.int8)
    fx_out = np.zeros(n + 1)
    miss_out = np.zeros(n + 1)
    en = np.zeros(N_ENERGY)
    dp = pgu_p[1] - pgu_p[0]
    p_pgu_max = pgu_p[-1]
    x = 0.0
    soc = soc0
    w_e = 0.0
    charging = False
    x_out[0], soc_out[0], mode_out[0] = 0.0, soc0, 1
    fz = m_drive * grav / N_WHEELS
    for k in range(n):
        v0 = vref[k]
        v1 = vref[k + 1]
        v = 0.5 * (v0 + v1)
        dx = v * dt
        f_aero, f_roll, f_grade, cth = road_loads(
            v, x + 0.5 * dx, grade_dx, grade_sin, grade_cos, m_total, crr, cda_half, grav
        )
        f_req = m_eff * (v1 - v0) / dt + f_aero + f_roll + f_grade
        if v0 <= 0.0 and v1 <= 0.0:
            f_req = min(f_req, 0.0)  # standing: held by the brakes
        fz_w = fz * cth
        fw, s, _limited = wheel_share(f_req, fz_w, peak_ratio, inv_ratio, inv_slip)
        w_w = wheel_speed(v, r, s, fw >= 0.0)
        w_m = gear * w_w
        t_req = (fw * r + c_b * w_w) / gear
        t_env = motor_max_torque(w_m, m_env, m_par)
        t_m = min(max(t_req, -t_env), t_env)
        if t_m < 0.0 and motor_electric_power(t_m, w_m, m_loss, m_par) >= 0.0:
            t_m = 0.0
        pe = N_WHEELS * motor_electric_power(t_m, w_m, m_loss, m_par)
        p_dis = max_discharge_power(soc, soc_min, b_tab, b_par)
        p_chg = max_charge_power(soc, b_tab, b_par)
        mode, p_cmd, charging = power_split(
            pe, soc, charging, soc_min, soc_max, alpha, p_dis, p_chg, p_pgu_max
        )
        p_pgu = p_cmd
        if mode == MODE_BRAKING and t_m > 0.0:
            t_m = 0.0
        t_m, _bus_limited = bus_limit(t_m, w_m, p_pgu + p_dis, p_chg, N_WHEELS, m_loss, m_par)
        pe = N_WHEELS * motor_electric_power(t_m, w_m, m_loss, m_par)
        f_x = N_WHEELS * (t_m * gear - c_b * w_w) / r
        f_brake = 0.0
        short = 0.0
        if f_req > f_x:
            short = f_req - f_x
        else:
            cap = N_WHEELS * (brake_c + brake_v * w_w) / r
            f_brake = min(f_x - f_req, cap)
        p_pgu, p_bat = bus_balance(pe, p_pgu, p_chg)
        soc, _cur, _voc, _res, bat_loss, de_chem = battery_step(soc, p_bat, dt, b_tab, b_par)
        w_e, d_ke, p_mech, fuel = pgu_engine(p_pgu, w_e, dt, dp, p_pgu_max, pgu_w, pgu_f, eta_g, j_pgu)
        book_step(
            en,
            dt,
            dx,
            fuel * lhv * dt,
            p_mech,
            p_pgu,
            eta_g,
            d_ke,
            p_bat,
            bat_loss,
            de_chem,
            pe,
            N_WHEELS * t_m * gear * w_w,
            N_WHEELS * c_b * w_w * w_w,
            f_x,
            r * w_w - v,
            f_brake,
            f_aero,
            f_roll,
            f_grade,
        )
        x += dx
        x_out[k + 1], soc_out[k + 1] = x, soc
        ppgu_out[k + 1], pbat_out[k + 1], fuel_out[k + 1], mode_out[k + 1] = p_pgu, p_bat, fuel, mode
        fx_out[k] = f_x
        miss_out[k] = short
    return vref.copy(), x_out, soc_out, ppgu_out, pbat_out, fuel_out, mode_out, fx_out, en, w_e, miss_out


@njit(cache=True, error_model="numpy")
def shadow_step(v1, v_s, f_avail, f_road, m_eff, dt):
    """Next speed of the shadow truck: full available force while behind, never ahead of the schedule."""
    return max(min(v_s + (f_avail - f_road) / m_eff * dt, v1), 0.0)


@njit(cache=True, error_model="numpy")
def hybrid_shadow(
    vref,
    dt,
    x_trace,
    soc_trace,
    missed,
    miss_threshold,
    grade_dx,
    grade_sin,
    grade_cos,
    m_total,
    m_drive,
    m_eff,
    r,
    crr,
    cda_half,
    c_b,
    grav,
    peak_ratio,
    m_loss,
    m_env,
    m_par,
    gear,
    b_tab,
    b_par,
    soc_min,
    p_pgu_max,
):
    """Speed deficit [m/s] behind the schedule where the quasi-static hybrid missed it.

    A shadow truck starts from the schedule speed when the first miss occurs and, while behind, drives with
    everything available at its own (lower) speed: the motor envelope, the PGU's maximum plus the battery's
    discharge power (at the run's SOC), the tyre peak; it rejoins the schedule once it catches up. Evaluating
    the limits at the shadow's speed handles hard limits (a motor beyond its top speed gives no torque at the
    schedule speed but full torque just below it). The deficit is comparable to forward mode's speed error.
    """
    n = vref.size - 1
    out = np.zeros(n + 1)
    d = 0.0
    fz = m_drive * grav / N_WHEELS
    for k in range(n):
        v1 = vref[k + 1]
        if d <= 0.0 and missed[k] <= miss_threshold:
            continue
        v_s = max(vref[k] - d, 0.0)
        f_aero, f_roll, f_grade, cth = road_loads(
            v_s, x_trace[k], grade_dx, grade_sin, grade_cos, m_total, crr, cda_half, grav
        )
        w_w = v_s / r
        w_m = gear * w_w
        t = motor_max_torque(w_m, m_env, m_par)
        p_avail = p_pgu_max + max_discharge_power(soc_trace[k], soc_min, b_tab, b_par)
        for _ in range(3):
            pe = N_WHEELS * motor_electric_power(t, w_m, m_loss, m_par)
            if pe > p_avail and t > 0.0:
                t *= p_avail / pe
            else:
                break
        f_av = min(N_WHEELS * (t * gear - c_b * w_w) / r, N_WHEELS * peak_ratio * fz * cth)
        v_new = shadow_step(v1, v_s, f_av, f_aero + f_roll + f_grade, m_eff, dt)
        d = v1 - v_new
        out[k + 1] = d
    return out


@njit(cache=True, error_model="numpy")
def table_shadow(
    vref,
    dt,
    x_trace,
    missed,
    miss_threshold,
    grade_dx,
    grade_sin,
    grade_cos,
    m_total,
    crr,
    cda_half,
    grav,
    m_eff,
    dv,
    f_avail_tab,
):
    """hybrid_shadow for a powertrain whose available tractive force is a table over speed (0, dv, ...)."""
    n = vref.size - 1
    out = np.zeros(n + 1)
    d = 0.0
    for k in range(n):
        v1 = vref[k + 1]
        if d <= 0.0 and missed[k] <= miss_threshold:
            continue
        v_s = max(vref[k] - d, 0.0)
        f_aero, f_roll, f_grade, _cth = road_loads(
            v_s, x_trace[k], grade_dx, grade_sin, grade_cos, m_total, crr, cda_half, grav
        )
        f_av = interp_uniform(v_s, 0.0, dv, f_avail_tab)
        v_new = shadow_step(v1, v_s, f_av, f_aero + f_roll + f_grade, m_eff, dt)
        d = v1 - v_new
        out[k + 1] = d
    return out
