#!/usr/bin/env python3
"""WLF shift of the sintering time (the sinter/wlf normal model) and the
experiment's heating protocol, for the heating example's post-processing.

  1/a_T = 10^(C1 (T - T_ref) / (C2 + T - T_ref)),  0 at T <= T_ref - C2,
  tau_s(T) = tau_s(T_ref) a_T;
the time at T_ref that sinters as much as a protocol T(t) (at the same force):
  t_eq = int dt / a_T(T(t)).
Temperatures in kelvin. The constants are read from the parameter file
(potentials/ps_110C_r1.5um.lmp: ps_Tref, ps_C1, ps_C2, ps_tau1).
"""
import os
import re

import numpy as np

KELVIN = 273.15
POTENTIALS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "potentials",
                          "ps_110C_r1.5um.lmp")


def potentials(path=POTENTIALS):
    """the numeric index-style variables of a LAMMPS parameter file, by name"""
    values = {}
    pattern = re.compile(r"^variable\s+(\w+)\s+index\s+([-+0-9.eE]+)")
    with open(path) as f:
        for line in f:
            m = pattern.match(line)
            if m:
                values[m.group(1)] = float(m.group(2))
    return values


def inverse_shift(T, T_ref, C1, C2):
    """1/a_T: how many times faster than at T_ref (0 at and below T_ref - C2)"""
    dT = np.asarray(T, dtype=float) - T_ref
    out = np.zeros_like(dT)
    ok = C2 + dT > 0
    out[ok] = 10.0 ** (C1 * dT[ok] / (C2 + dT[ok]))
    return out if out.ndim else float(out)


def rereference(C1, C2, T_old, T_new):
    """WLF constants of the same shift referred to another temperature"""
    C2_new = C2 + (T_new - T_old)
    return C1 * C2 / C2_new, C2_new


class Protocol:
    """heat from T_start at rate (K/s) to T_hold, hold, quench at quench_rate down to
    T_end; t = 0 at the start of heating (examples/heating/in.heating)"""

    def __init__(self, T_start, T_hold, hold, rate=0.25, quench_rate=5.0, T_end=None, wlf=None):
        self.wlf = wlf or potentials()
        self.T_start, self.T_hold, self.hold, self.rate = T_start, T_hold, hold, rate
        self.quench_rate = quench_rate
        self.T_end = self.wlf["ps_Tref"] - self.wlf["ps_C2"] if T_end is None else T_end
        self.t_ramp = (T_hold - T_start) / rate
        self.t_q = self.t_ramp + hold
        self.t_end = self.t_q + (T_hold - self.T_end) / quench_rate

    def temperature(self, t):
        t = np.asarray(t, dtype=float)
        return (self.T_start + self.rate * np.clip(t, 0.0, self.t_ramp)
                - self.quench_rate * np.clip(t - self.t_q, 0.0, self.t_end - self.t_q))

    def equivalent_time(self, t=None, points=100001):
        """time at T_ref with the same sintering, from 0 to t (default: the end), by
        the trapezoidal rule on each segment (ramp, hold, quench) of the protocol"""
        t = self.t_end if t is None else t
        w = self.wlf
        total = 0.0
        for a, b in ((0.0, self.t_ramp), (self.t_ramp, self.t_q), (self.t_q, self.t_end)):
            b = min(b, t)
            if b > a:
                ts = np.linspace(a, b, points)
                f = inverse_shift(self.temperature(ts), w["ps_Tref"], w["ps_C1"], w["ps_C2"])
                total += float(np.trapz(f, ts))
        return total
