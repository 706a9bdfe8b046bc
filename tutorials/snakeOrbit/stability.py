#!/usr/bin/python3
"""Linear stability of a straight fiber chain on the compression axis of
planar extension, for fiberFoam's two hydrodynamic models, written from the
equations of docs/model.md ("Fibers", "Hydrodynamics", "Unknowns and
balance equations", "Bending") and independent of the code (no fiberFoam
library, no fiberFoam output is read).

Set-up. Planar extension u = (edot x, -edot y, 0). A straight chain of N
equal segments (length l, diameter d, L = N l) lies on the compression
axis y, centred on the stagnation point. Small in-plane lateral
perturbation: segment i has centre x = X_i and angle phi_i from the y axis
(p_i = (sin phi_i, cos phi_i)); a point at arm r from the centre is at
(X_i + r phi_i, y_i + r). Each segment is a set of sample points q at arms
r_q with a normal and an axial drag coefficient (cN_q, cA_q) [N s/m] and a
rotational resistance beta_i [N m s]:
  beadChain:   points = the beads (N_b = round(L/d) over the fiber at
               S_k = (k - 1/2) L/N_b, a bead on a hinge halved between
               the two segments), cN = cA = xi = 6 pi eta a (isotropic
               Stokes drag), beta_i = sum 8 pi eta a^3;
  slenderBody: zeta_perp = 4 pi eta/(ln 2rp + 1/2),
               zeta_par = 2 pi eta/(ln 2rp - 1/2), integrated exactly
               (2-point Gauss, exact for these integrands),
               beta_i = zeta_perp l L^2/(6 (re^2 - 1)), re = 1.24 rp/sqrt(ln rp).
Base state: the chain at rest, axial drag f_y = -cA edot y, so the
compressive hinge force P_j = edot sum_{q before hinge j} cA_q (-y_q)
(parabolic, P(s) = edot zeta_par s (L - s)/2 for slender bodies).
First order (w = u - v, normal n = (1, -phi)):
  n.w = edot X_i - Xdot_i + edot phi_i y_i + r (2 edot phi_i - phidot_i)
  lateral force on a point: cN n.w - cA edot phi_i (y_i + r)
  torque about the centre:  -r cN n.w
  segment i:  sum_q lateral + Q_i - Q_{i+1} = 0
              sum_q torque - (l/2) phi_i (P_i + P_{i+1})
                + (l/2)(Q_i + Q_{i+1}) + M_i - M_{i+1} + beta_i phidot_i = 0
  hinges:     Xdot_i + (l/2) phidot_i = Xdot_{i+1} - (l/2) phidot_{i+1}
  bending:    M_j = (E I/l)(phi_j - phi_{j-1}),  I = pi d^4/64
with Q the lateral hinge forces (Q_1 = Q_{N+1} = 0). The rates of the
hinge angles theta_j = phi_j - phi_{j-1} (j = 2..N) depend on the shape
only (a translation or a rigid rotation adds a rigid motion), so
theta' = G theta with an (N-1) x (N-1) matrix G = G_flow + G_bend (the
flow part scales with eta edot, the bending part with E); the growth rate
of the bow is the largest real eigenvalue of G, the onset where it
crosses zero. The rigid modes (lateral drift at +edot, rotation away from
the axis) are not bending modes and are not counted.

Discrete scheme. fiberFoam's default integrator is AB2 with implicit
bending (IMEX, docs/model.md "Time integration"): per step
  r_x = 3/2 G_f theta_n - 1/2 G_f theta_{n-1},
  (I - dt G_b) dr = G_b (theta_n + dt r_x),  theta_{n+1} = theta_n + dt (r_x + dr),
whose dominant root z gives the rate ln(z)/dt that a run at dt measures.

Continuum limits (N -> infinity): Young & Shelley (2007) use local slender
body theory, zeta_perp = 8 pi eta/c, zeta_par = 4 pi eta/c,
c = -ln(eps^2 e) = 2 ln(2 rp) - 1 (eps = a/L), no rotational resistance,
and find the first buckling at mu = 8 pi eta edot L^4/(E I c) = 153.2;
`ysCheck` reproduces it with this discretisation.

    stability.py [--model beadChain|slenderBody|both] [--N 16] [--rp 40]
                 [--d 0.01] [--E 1e9] [--eta 1000] [--ys]
"""
import argparse
import math
import sys

import numpy as np


def fiberGeometry(N, rp, d):
    L = rp*d
    return L, L/N


def samplePoints(model, N, rp, d, eta):
    """Per segment: list of (r, cN, cA) about its centre, and beta_i."""
    L, l = fiberGeometry(N, rp, d)
    a = d/2
    points = [[] for _ in range(N)]
    beta = np.zeros(N)
    if model == "beadChain":
        Nb = max(1, round(L/d))
        h = L/Nb
        xi = 6*math.pi*eta*a
        b0 = 8*math.pi*eta*a**3
        for k in range(Nb):
            S = (k + 0.5)*h
            i = min(int(S/l), N - 1)
            owners = [(i, 1.0)]
            for j in (i, i + 1):            # on the hinge at j*l (j = 1..N-1)
                if 0 < j < N and abs(S - j*l) < 1e-9*h:
                    owners = [(j - 1, 0.5), (j, 0.5)]
            for seg, w in owners:
                r = S - (seg + 0.5)*l
                points[seg].append((r, w*xi, w*xi))
                beta[seg] += w*b0
    elif model in ("slenderBody", "youngShelley"):
        rpc = max(rp, 2.0)
        ln2rp = math.log(2*rpc)
        if model == "slenderBody":
            zN = 4*math.pi*eta/(ln2rp + 0.5)
            zA = 2*math.pi*eta/(ln2rp - 0.5)
            re = 1.24*rpc/math.sqrt(math.log(rpc))
            bPerLength = zN*L**2/(6*(re**2 - 1))
        else:
            c = 2*ln2rp - 1
            zN = 8*math.pi*eta/c
            zA = 4*math.pi*eta/c
            bPerLength = 0.0
        g = l/(2*math.sqrt(3))
        for i in range(N):
            points[i] = [(-g, zN*l/2, zA*l/2), (g, zN*l/2, zA*l/2)]
            beta[i] = bPerLength*l
    else:
        raise ValueError(model)
    return points, beta


def rateMatrices(model, N, rp, d, eta, E, edot):
    """G_flow (at edot) and G_bend (at E): theta' = (G_flow + G_bend) theta."""
    L, l = fiberGeometry(N, rp, d)
    points, beta = samplePoints(model, N, rp, d, eta)
    yc = np.array([(i + 0.5)*l - L/2 for i in range(N)])
    # compressive hinge forces P_1..P_{N+1} (P_1 = P_{N+1} = 0)
    P = np.zeros(N + 1)
    for i in range(N):
        P[i + 1] = P[i] + edot*sum(cA*(-(yc[i] + r)) for r, cN, cA in points[i])
    kh = E*math.pi*d**4/64/l
    # unknowns z = [Xdot_1..N, phidot_1..N, Q_2..N]
    nz = 3*N - 1
    iX = lambda i: i
    iP = lambda i: N + i
    iQ = lambda j: 2*N + j - 1          # j = 1..N-1 (hinge between i-1, i)
    A = np.zeros((nz, nz))
    # right-hand sides per unit state, split flow / bending
    # state s = [X_1..N, phi_1..N]
    Bf = np.zeros((nz, 2*N))
    Bb = np.zeros((nz, 2*N))
    for i in range(N):
        rf, rt = 2*i, 2*i + 1           # force and torque rows
        for r, cN, cA in points[i]:
            # n.w = edot X - Xdot + edot phi y + r (2 edot phi - phidot)
            # force row: move the unknowns to the left: -(...)
            A[rf, iX(i)] += cN
            A[rf, iP(i)] += cN*r
            Bf[rf, iX(i)] += cN*edot
            Bf[rf, N + i] += cN*edot*yc[i] + cN*r*2*edot - cA*edot*(yc[i] + r)
            # torque -r cN n.w
            A[rt, iX(i)] += -r*cN
            A[rt, iP(i)] += -r*cN*r
            Bf[rt, iX(i)] += -r*cN*edot
            Bf[rt, N + i] += -r*cN*(edot*yc[i] + 2*edot*r)
        # rotational drag + beta phidot -> left side -beta phidot
        A[rt, iP(i)] += -beta[i]
        # tension: -(l/2) phi (P_i + P_{i+1})
        Bf[rt, N + i] += -(l/2)*(P[i] + P[i + 1])
        # hinge forces
        if i > 0:
            A[rf, iQ(i)] -= 1           # + Q_i
            A[rt, iQ(i)] -= l/2
        if i < N - 1:
            A[rf, iQ(i + 1)] += 1       # - Q_{i+1}
            A[rt, iQ(i + 1)] -= l/2
        # bending M_i - M_{i+1}, M_j = kh (phi_j - phi_{j-1})
        if i > 0:
            Bb[rt, N + i] += kh
            Bb[rt, N + i - 1] -= kh
        if i < N - 1:
            Bb[rt, N + i + 1] -= kh
            Bb[rt, N + i] += kh
    # equations: A z = B s with the signs above: rows hold
    # sum(...) = 0  ->  -A_unknown z + B s = 0
    for i in range(N - 1):
        row = 2*N + i
        A[row, iX(i)] = 1
        A[row, iP(i)] = l/2
        A[row, iX(i + 1)] = -1
        A[row, iP(i + 1)] = l/2
    Ainv = np.linalg.inv(A)

    def thetaRates(B):
        G = np.zeros((N - 1, N - 1))
        for j in range(1, N):           # unit angle at hinge j (between j-1, j)
            phi = np.zeros(N)
            phi[j:] = 1.0
            X = np.zeros(N)
            for i in range(1, N):
                X[i] = X[i - 1] + (l/2)*(phi[i - 1] + phi[i])
            s = np.concatenate([X, phi])
            z = Ainv @ (B @ s)
            phidot = z[N:2*N]
            G[:, j - 1] = phidot[1:] - phidot[:-1]
        return G

    return thetaRates(Bf), thetaRates(Bb), P


def growthRates(model, N, rp, d, eta, E, edot):
    Gf, Gb, _ = rateMatrices(model, N, rp, d, eta, E, edot)
    ev, vec = np.linalg.eig(Gf + Gb)
    return ev, vec


def largestRate(model, N, rp, d, eta, E, edot, symmetric=None):
    """Largest real part of the bending-mode rates; symmetric True/False
    restricts to bows mirror-symmetric (C) / antisymmetric (S) about the
    middle."""
    ev, vec = growthRates(model, N, rp, d, eta, E, edot)
    best = -np.inf
    for k in range(len(ev)):
        v = np.real(vec[:, k])
        sym = np.linalg.norm(v - v[::-1]) < np.linalg.norm(v + v[::-1])
        if symmetric is None or sym == symmetric:
            best = max(best, ev[k].real)
    return best


def onset(model, N, rp, d, eta, E, symmetric=None):
    """eta edot where the largest bending-mode rate crosses zero."""
    f = lambda e: largestRate(model, N, rp, d, eta, E, e/eta, symmetric)
    # bracket (the rate grows monotonically with eta edot), then bisect in log
    lo, hi = 1e-12*E, 1e-12*E
    while f(hi) < 0:
        lo, hi = hi, 2*hi
    for _ in range(200):
        mid = math.sqrt(lo*hi)
        if f(mid) < 0:
            lo = mid
        else:
            hi = mid
        if hi/lo - 1 < 1e-12:
            break
    return 0.5*(lo + hi)


def imexRate(Gf, Gb, dt):
    """Growth rate of AB2 + implicit bending (IMEX) at step dt."""
    n = Gf.shape[0]
    Id = np.eye(n)
    Minv = np.linalg.inv(Id - dt*Gb)
    # theta_{n+1} = theta_n + dt (r_x + dr),  r_x = 1.5 Gf th_n - 0.5 Gf th_{n-1}
    # dr = Minv Gb (th_n + dt r_x)
    Cn = 1.5*Gf
    Cm = -0.5*Gf
    Tn = Id + dt*(Cn + Minv @ Gb @ (Id + dt*Cn))
    Tm = dt*(Cm + Minv @ Gb @ (dt*Cm))
    comp = np.block([[Tn, Tm], [Id, np.zeros((n, n))]])
    z = np.linalg.eigvals(comp)
    zmax = z[np.argmax(np.abs(z))]
    return math.log(abs(zmax))/dt


def forgacsMason(rp, E):
    """(eta gdot)_crit = E (ln 2rp - 1.75)/(2 rp^4) (docs/model.md)."""
    return E*(math.log(2*rp) - 1.75)/(2*rp**4)


def youngShelley(rp, d, E, mu=153.2):
    """eta edot of Young & Shelley's first buckling, mu = 8 pi eta edot L^4/(E I c)."""
    L = rp*d
    c = 2*math.log(2*rp) - 1
    I = math.pi*d**4/64
    return mu*E*I*c/(8*math.pi*L**4)


def ysCheck(rp=40, d=0.01, E=1e9, eta=1000.0):
    """mu of the first threshold of the Young & Shelley model, N -> inf."""
    L = rp*d
    c = 2*math.log(2*rp) - 1
    I = math.pi*d**4/64
    out = []
    for N in (32, 64, 128):
        ee = onset("youngShelley", N, rp, d, eta, E)
        out.append((N, 8*math.pi*ee*L**4/(E*I*c)))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", default="both")
    ap.add_argument("--N", type=int, default=16)
    ap.add_argument("--rp", type=float, default=40)
    ap.add_argument("--d", type=float, default=0.01)
    ap.add_argument("--E", type=float, default=1e9)
    ap.add_argument("--eta", type=float, default=1000.0)
    ap.add_argument("--ys", action="store_true", help="check Young & Shelley's 153.2")
    args = ap.parse_args()
    models = ["beadChain", "slenderBody"] if args.model == "both" else [args.model]
    fm = forgacsMason(args.rp, args.E)
    ys = youngShelley(args.rp, args.d, args.E)
    print(f"# N {args.N}, rp {args.rp:g}, d {args.d:g} m, E {args.E:g} Pa, eta {args.eta:g} Pa s")
    print(f"# Forgacs-Mason (eta gdot)_crit = {fm:.6g} Pa; in compression (eta edot)_FM = {fm/2:.6g} Pa")
    print(f"# Young & Shelley (mu = 153.2) eta edot = {ys:.6g} Pa")
    for m in models:
        e0 = onset(m, args.N, args.rp, args.d, args.eta, args.E)
        eS = onset(m, args.N, args.rp, args.d, args.eta, args.E, symmetric=False)
        print(f"{m}: onset eta edot = {e0:.6g} Pa = {2*e0/fm:.4f} (eta gdot)_crit/2,"
              f" {e0/ys:.4f} x Young-Shelley; S mode at {eS:.6g} Pa")
        if m == "slenderBody":
            for n in (32, 64, 128):
                print(f"  slenderBody N {n}: {onset(m, n, args.rp, args.d, args.eta, args.E):.6g} Pa")
    if args.ys:
        for N, mu in ysCheck(args.rp, args.d, args.E, args.eta):
            print(f"youngShelley model N {N}: first threshold mu = {mu:.2f}")


if __name__ == "__main__":
    sys.exit(main())
