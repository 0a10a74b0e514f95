"""The independent evaluation of the controller's laws (numpy, not calling the Rust code),
shared by the FMI 2.0 tests (test_controller.py) and the FMI 3.0 ones (test_fmi3.py)."""
import numpy as np

N = 3


def nxt(a):  # a_{i+1}, ring: n + 1 = 1
    return np.roll(a, -1)


def prv(a):  # a_{i-1}, ring: 1 - 1 = n
    return np.roll(a, 1)


class Reference:
    """Eq. (6)-(12) of Sun, Ren, Mills et al. (2006), with the integral of eq. (7) advanced
    by explicit Euler over each communication step (inputs held)."""

    def __init__(self, p, n=N):
        self.p = p
        self.n = n
        self.integral = np.zeros(n)

    def coupling(self, qd, vd, ad):
        p = self.p
        if p["coupling"] == 1:  # eq. (23): s = 1/q^d
            s = 1.0 / qd
            return s, -vd / qd**2, -ad / qd**2 + 2.0 * vd**2 / qd**3
        s = np.array([p[f"s_{i}"] for i in range(1, self.n + 1)])
        return s, np.zeros(self.n), np.zeros(self.n)

    def terms(self, x):
        qd, vd, ad, q, v = x
        s, sd, sdd = self.coupling(qd, vd, ad)
        dq, ddq = qd - q, vd - v
        eps = s * dq - nxt(s * dq)                                  # eq. (6)
        deps = sd * dq + s * ddq - nxt(sd * dq + s * ddq)
        d, dd = eps - prv(eps), deps - prv(deps)
        return s, sd, sdd, dq, ddq, eps, d, dd

    def output(self, x):
        p = self.p
        qd, vd, ad, q, v = x
        s, sd, sdd, dq, ddq, eps, d, dd = self.terms(x)
        beta, lam = p["beta"], p["Lambda"]
        e = s * dq + beta * self.integral                           # eq. (7)
        de = sd * dq + s * ddq + beta * d                           # eq. (8)
        u = s * vd + sd * dq + beta * d + lam * e                   # eq. (9)
        du = sd * vd + s * ad + sdd * dq + sd * ddq + beta * dd + lam * de
        r = u - s * v                                               # eq. (10)
        a, b, c = (du - sd * v) / s, u / s, r / s
        kn = p["DeltaH"] * np.abs(a) + p["DeltaC"] * np.abs(b)      # eq. (12)
        w = p["sat_width"]
        sw = np.tanh(c / w) if w > 0 else np.sign(c)
        kh = np.array([p[f"KH_{i}"] for i in range(1, self.n + 1)])
        kc = np.array([p[f"KC_{i}"] for i in range(1, self.n + 1)])
        kr = np.array([p[f"Kr_{i}"] for i in range(1, self.n + 1)])
        tau = kh * a + kc * b + kr * c + sw * kn + s * p["Keps"] * d  # eq. (11)
        if p["tau_max"] > 0:
            tau = np.clip(tau, -p["tau_max"], p["tau_max"])
        return tau, eps, e

    def advance(self, x, h):
        self.integral += h * self.terms(x)[6]


def params(rng, coupling, sat_width, n=N):
    p = {"law": 1, "coupling": coupling, "beta": 7.0, "Lambda": 35.0, "Keps": 12.0,
         "DeltaH": 0.7, "DeltaC": 3.0, "sat_width": sat_width, "tau_max": 0.0}
    for i in range(1, n + 1):
        p[f"KH_{i}"] = rng.uniform(1, 10)
        p[f"KC_{i}"] = rng.uniform(5, 50)
        p[f"Kr_{i}"] = rng.uniform(100, 900)
        p[f"s_{i}"] = rng.uniform(10, 60) * rng.choice([-1, 1])
    return p


def pid_tau(x, integral, kp, ki, kd):
    """Independent joint PID: tau = Kp dq + Ki int(dq) + Kd dq'."""
    dq, ddq = x[0] - x[3], x[1] - x[4]
    return kp * dq + ki * integral + kd * ddq
