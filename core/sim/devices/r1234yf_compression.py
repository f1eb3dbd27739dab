#!/usr/bin/env python3
"""Isentropic compression of R1234yf from saturated vapour, for the heat pump.

Writes core/sim/devices/R1234yfCompressionTable.h: on the 5 K grid of the
saturation table (R1234yf.cpp), for every evaporating temperature T_e and
condensing temperature T_c, the isentropic enthalpy rise from saturated
vapour at T_e to the saturation pressure of T_c, divided by the logarithm of
the pressure ratio, and the isentropic discharge temperature.

    psi(T_e, T_c) = (h(p_sat(T_c), s_g(T_e)) - h_g(T_e)) / ln(p_sat(T_c) / p_sat(T_e))

psi is smooth and nearly flat (for an ideal gas of constant c_p it would be
p/rho * k/(k-1) * (Pi^((k-1)/k) - 1) / ln Pi), so a monotone piecewise cubic
reproduces it far better than it would the enthalpy rise itself, and the
product psi * ln Pi is exactly zero at zero lift. At T_c = T_e psi is its
limit p/rho_g (dh = dp/rho along an isentrope). Below the diagonal
(T_c < T_e) the same construction gives an expansion; the heat pump never
runs there (its lift guard), but the
interpolation across the diagonal needs neighbours on both sides. Where the
isentrope ends inside the two-phase dome the end state is the wet mixture at
T_c; h(p, s) is C1 across the saturated-vapour line (dh/ds = T and dh/dp =
1/rho on both sides), so psi stays smooth there.

Equation of state: Richter, McLinden, Lemmon, J. Chem. Eng. Data 56 (2011)
3254-3264, doi:10.1021/je200369m, Table 3 and the ideal-gas part of their
eq. 4; coefficients as listed in CoolProp's fluid file dev/fluids/R1234yf.json
(the version before the 2022 Lemmon-Akasaka update). Reference state IIR
(h = 200 kJ/kg, s = 1 kJ/(kg K) for saturated liquid at 0 degC), set by the
two constants of the ideal-gas part below; the script checks it.

Standard library only: python3 core/sim/devices/r1234yf_compression.py
"""

import math
import os

R = 8.314472  # J/(mol K), as in the equation of state
M = 0.1140415928  # kg/mol
TC = 367.85  # K
RHOC = 4170.0  # mol/m3

# Residual part: sum n d^d t^t exp(-d^l) (l = 0: no exponential) ...
POWER = [  # n, t, d, l
    (0.04592563, 1.0, 4, 0), (1.546958, 0.32, 1, 0), (-2.355237, 0.929, 1, 0),
    (-0.4827835, 0.94, 2, 0), (0.1758022, 0.38, 3, 0), (-1.210006, 2.28, 1, 2),
    (-0.6177084, 1.76, 3, 2), (0.6805262, 0.97, 2, 1), (-0.6968555, 2.44, 2, 2),
    (-0.02695779, 1.05, 7, 1),
]
# ... plus Gaussian terms n d^d t^t exp(-eta (d - eps)^2 - beta (t - gamma)^2).
GAUSS = [  # n, t, d, eta, beta, gamma, eps
    (1.389966, 1.4, 1, 1.02, 1.42, 1.13, 0.712), (-0.4777136, 3.0, 1, 1.336, 2.31, 0.67, 0.91),
    (-0.1975184, 3.5, 3, 1.055, 0.89, 0.46, 0.677), (-1.147646, 1.0, 3, 5.84, 80.0, 1.28, 0.718),
    (0.0003428541, 3.5, 2, 16.2, 108.0, 1.2, 1.64),
]
# Ideal-gas part: ln d + A1 + A2 t + C ln t + sum v_i ln(1 - exp(-u_i t)).
A1, A2, C_LOG = -12.837928, 8.042605, 4.944
PLANCK = [(7.549, 718.0 / TC), (1.537, 877.0 / TC), (2.03, 4465.0 / TC), (7.455, 1755.0 / TC)]


def residual(delta, tau):
    """alpha_r and its derivatives: (a, a_d, a_t, a_dd)."""
    a = ad = at = add = 0.0
    for n, t, d, l in POWER:
        e = math.exp(-delta**l) if l else 1.0
        f = n * delta**d * tau**t * e
        g = d - (l * delta**l if l else 0.0)  # delta * d(ln f)/d delta
        a += f
        ad += f * g / delta
        at += f * t / tau
        add += f * (g * (g - 1) - (l * l * delta**l if l else 0.0)) / delta**2
    for n, t, d, eta, beta, gamma, eps in GAUSS:
        f = n * delta**d * tau**t * math.exp(-eta * (delta - eps) ** 2 - beta * (tau - gamma) ** 2)
        g = d / delta - 2 * eta * (delta - eps)
        a += f
        ad += f * g
        at += f * (t / tau - 2 * beta * (tau - gamma))
        add += f * (g * g - d / delta**2 - 2 * eta)
    return a, ad, at, add


def ideal(delta, tau):
    """alpha_0 and d alpha_0 / d tau."""
    a = math.log(delta) + A1 + A2 * tau + C_LOG * math.log(tau)
    at = A2 + C_LOG / tau
    for v, u in PLANCK:
        a += v * math.log(1 - math.exp(-u * tau))
        at += v * u / (math.exp(u * tau) - 1)
    return a, at


def state(rho, T):
    """p [Pa], h [J/kg], s [J/(kg K)], dp/drho, g [J/kg] at molar density rho and T."""
    delta, tau = rho / RHOC, TC / T
    ar, ard, art, ardd = residual(delta, tau)
    a0, a0t = ideal(delta, tau)
    p = rho * R * T * (1 + delta * ard)
    dpdrho = R * T * (1 + 2 * delta * ard + delta * delta * ardd)
    h = R * T * (1 + tau * (a0t + art) + delta * ard) / M
    s = R * (tau * (a0t + art) - a0 - ar) / M
    g = R * T * (1 + a0 + ar + delta * ard) / M
    return p, h, s, dpdrho, g


def density(p, T, guess):
    """Molar density at p and T by Newton from guess (vapour: ideal gas)."""
    rho = guess
    for _ in range(200):
        pp, _, _, dp, _ = state(rho, T)
        step = (pp - p) / dp
        while rho - step <= 0:
            step *= 0.5
        rho -= step
        if abs(step) < 1e-13 * rho:
            return rho
    raise RuntimeError(f"no density at p={p}, T={T}")


def saturation(T):
    """(p, rho_liquid, rho_vapour) from equal pressure and Gibbs energy."""
    theta = 1 - T / TC
    n = [-6.12721, -0.904443, 2.09187, -3.39639, -1.90712, -47.1555]
    t = [0.978, 1.128, 1.875, 2.579, 5.3, 12.869]
    p = 3382200 * math.exp(TC / T * sum(a * theta**b for a, b in zip(n, t)))
    rl = density(p, T, 1.3e4)
    rv = density(p, T, p / (R * T))
    for _ in range(100):  # Newton on p: g_l(p) - g_v(p) = 0, dg/dp = 1/(rho M)
        rl = density(p, T, rl)
        rv = density(p, T, rv)
        gl, gv = state(rl, T)[4], state(rv, T)[4]
        dp = (gl - gv) / (1 / (rv * M) - 1 / (rl * M))
        p += dp
        if abs(dp) < 1e-13 * p:
            break
    return p, density(p, T, rl), density(p, T, rv)


def isentropic(p, s, T0, rho0):
    """(T, h) at pressure p and entropy s on the vapour branch, Newton on T."""
    T, rho = T0, rho0
    for _ in range(100):
        rho = density(p, T, rho)
        _, h, ss, _, _ = state(rho, T)
        # ds/dT at constant p = c_p / T, taken by a central difference.
        e = 1e-4
        s1 = state(density(p, T + e, rho), T + e)[2]
        s0 = state(density(p, T - e, rho), T - e)[2]
        dT = (s - ss) / ((s1 - s0) / (2 * e))
        T += dT
        if abs(dT) < 1e-10:
            break
    rho = density(p, T, rho)
    return T, state(rho, T)[1]


def main():
    temps = [-40 + 5 * k for k in range(25)]
    sat = {}
    for tc in temps:
        T = tc + 273.15
        p, rl, rv = saturation(T)
        _, hl, sl, _, _ = state(rl, T)
        _, hv, sv, _, _ = state(rv, T)
        sat[tc] = (p, rv, hl, hv, sv, sl)
    # Check of the reference state and of the saturation table in R1234yf.cpp.
    _, _, hl0, _, _, _ = sat[0]
    sl0 = state(saturation(273.15)[1], 273.15)[2]
    assert abs(hl0 - 200000) < 1 and abs(sl0 - 1000) < 0.01, (hl0, sl0)
    for tc in (-40, -30, 0, 30, 65, 80):
        p, rv, hl, hv, _, _ = sat[tc]
        print(f"# {tc:4d} degC  p {p:11.3f} Pa  rho_g {rv * M:9.6f}  h_f {hl:10.2f}  h_g {hv:10.2f}")

    rows = []
    for te in temps:
        pe, rve, _, hve, sve, _ = sat[te]
        row = []
        for tc in temps:
            pc, rvc, hlc, hvc, svc, slc = sat[tc]
            if tc == te:
                row.append((pe / (rve * M), te))
                continue
            if sve <= svc:
                # The isentrope ends inside the dome: R1234yf's saturated-vapour
                # entropy rises with temperature between about -10 and 60 degC,
                # so compressing saturated vapour across that range ends wet.
                h = hlc + (sve - slc) / (svc - slc) * (hvc - hlc)
                T = tc + 273.15
            else:
                T, h = isentropic(pc, sve, tc + 273.15 + 5, rvc * 0.9)
            row.append(((h - hve) / math.log(pc / pe), T - 273.15))
        rows.append(row)

    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "R1234yfCompressionTable.h")
    with open(out, "w") as f:
        f.write("#pragma once\n\n")
        f.write("// Generated by r1234yf_compression.py (same directory) from the Richter et al.\n")
        f.write("// (2011) equation of state; do not edit by hand. Rows: evaporating temperature,\n")
        f.write("// columns: condensing temperature, both -40, -35, ..., 80 degC. Each entry:\n")
        f.write("// psi [J/kg] = isentropic enthalpy rise from saturated vapour at T_e to\n")
        f.write("// p_sat(T_c), divided by ln(p_sat(T_c) / p_sat(T_e)); and the isentropic\n")
        f.write("// discharge temperature [degC].\n\n")
        f.write("#include <array>\n\nnamespace tmsarch::r1234yf::detail {\n\n")
        f.write("struct CompressionNode {\n  double psi_J_per_kg, discharge_C;\n};\n")
        f.write("// One row of the grid per line.\n// clang-format off\n")
        f.write(f"inline constexpr std::array<std::array<CompressionNode, 25>, 25> kCompression{{{{\n")
        for row in rows:
            f.write("    {{" + ", ".join(f"{{{v:.9g}, {t:.7g}}}" for v, t in row) + "}},\n")
        f.write("}};\n// clang-format on\n\n}  // namespace tmsarch::r1234yf::detail\n")
    # A few values for the record.
    for te, tc in ((-20, 50), (-10, 40), (0, 40), (-28, 60)):
        i, j = temps.index(te) if te in temps else None, temps.index(tc)
        if i is None:
            continue
        psi, t2 = rows[i][j]
        pe, pc = sat[te][0], sat[tc][0]
        print(f"# T_e {te} T_c {tc}: Pi {pc / pe:.3f}  dh_s {psi * math.log(pc / pe) / 1000:.3f} kJ/kg  T_2s {t2:.2f} degC")


if __name__ == "__main__":
    main()
