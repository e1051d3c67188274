"""The tippe top's inversion from Python: simulate it with tt, plot theta(t)
and D(t) (Routh's function) with matplotlib, and measure what it costs
against tt's own command and against scipy's DOP853 integrating the same
equations.

    python examples/python/inversion.py [FIGURE.png]

Needs the package (pip install ./tt-py), matplotlib and scipy. The `tt`
command is taken from target/release/tt if it was built
(cargo build --release -p tt); otherwise that comparison is left out.
"""

import pathlib
import statistics
import subprocess
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from scipy.integrate import solve_ivp

import tt

REPEATS = 21


def median_time(function, repeats=REPEATS):
    """The median wall time of `function()` over `repeats` calls (s)."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


# --- the run -----------------------------------------------------------------
run = tt.simulate()  # the paper's top, theta = 0.1, omega3 = 155 rad/s, 12 s
print(run.report)
print(f"theta crosses pi/2 at t = {run.events['theta_crosses_half_pi']:.4f} s")

# --- the figure --------------------------------------------------------------
figure_path = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "inversion.png")
fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(7, 5), constrained_layout=True)
top.plot(run.t, run.theta, color="tab:blue")
top.axhline(np.pi / 2, color="grey", lw=0.8, ls="--")
top.set_ylabel(r"$\theta$ (rad)")
top.set_title("The tippe top inverts (tt.simulate, default run)")
bottom.plot(run.t, run.routh, color="tab:orange")
bottom.set_ylabel("D, Routh's function")
bottom.set_xlabel("t (s)")
fig.savefig(figure_path, dpi=110)
print(f"figure: {figure_path}")

# --- what it costs -----------------------------------------------------------
# The same run made inside the extension with no Python object (the
# baseline), interleaved call by call with tt.simulate() so that both see the
# same machine.
rust_times, python_times = [], []
for _ in range(4 * REPEATS):
    rust_times.append(tt._native.time_default_run(1)[0])
    start = time.perf_counter()
    tt.simulate()
    python_times.append(time.perf_counter() - start)
python_call = statistics.median(python_times)
rust_call = statistics.median(rust_times)
overhead = statistics.median(p / r for p, r in zip(python_times, rust_times)) - 1
print(f"tt.simulate() from Python:     {python_call * 1e3:8.2f} ms (median of {len(python_times)})")
print(f"the same run inside Rust:      {rust_call * 1e3:8.2f} ms")
print(f"  binding overhead:            {100 * overhead:8.1f} % (median of the call-by-call ratios)")

cli = pathlib.Path(__file__).resolve().parents[2] / "target" / "release" / "tt"
if cli.exists():
    process = median_time(lambda: subprocess.run([str(cli), "simulate"], capture_output=True, check=True))
    print(f"tt simulate (a process):       {process * 1e3:8.2f} ms")

# scipy's DOP853 on the same equations: the Euler form that tt derived,
# evaluated by tt.eval at each step (the state theta, theta_dot, phi_dot,
# omega3, nu_x, nu_y; the outputs start with the five second derivatives).
params = {}


def rates(_t, y):
    second = tt.eval("tippe-top", params, y[None, :])[0, :5]
    return np.concatenate(([y[1]], second))


y0 = np.array(list(tt.describe("tippe-top")["state"].values()))
start = time.perf_counter()
solution = solve_ivp(rates, (0.0, 12.0), y0, method="DOP853", rtol=1e-10, atol=1e-12, dense_output=True)
scipy_time = time.perf_counter() - start
euler = tt.simulate(form="euler")
crossing = solution.sol(np.linspace(0, 12, 12001))[0]
t_half = np.linspace(0, 12, 12001)[np.argmax(crossing > np.pi / 2)]
print(f"scipy DOP853, same equations:  {scipy_time * 1e3:8.2f} ms ({solution.nfev} evaluations)")
print(f"  {scipy_time / python_call:.0f} times tt.simulate(); theta crosses pi/2 at {t_half:.3f} s (tt: "
      f"{euler.events['theta_crosses_half_pi']:.3f} s); theta(12) = {solution.y[0, -1]:.6f} (tt: {euler.theta[-1]:.6f})")

# tt.eval over many states at once
rng = np.random.default_rng(1)
states = y0 + rng.uniform(-0.05, 0.05, size=(1_000_000, 6)) * np.array([1, 1, 1, 100, 0.1, 0.1])
per_call = median_time(lambda: tt.eval("tippe-top", params, states), repeats=5)
print(f"tt.eval on 1e6 states:         {per_call * 1e3:8.2f} ms ({1e6 / per_call / 1e6:.1f} M states/s)")

# The GIL is released: 8 default runs on each of two threads against the
# same 16 runs one after another, through tt.simulate() and, as the
# machine's own limit, made inside the extension with no Python at all.
import threading


def on_threads(work, count):
    threads = [threading.Thread(target=work) for _ in range(count)]
    start = time.perf_counter()
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    return time.perf_counter() - start


for label, work in (
    ("tt.simulate()", lambda: [tt.simulate() for _ in range(8)]),
    ("inside Rust", lambda: tt._native.time_default_run(8)),
):
    alone = statistics.median(on_threads(work, 1) * 2 for _ in range(5))
    two = statistics.median(on_threads(work, 2) for _ in range(5))
    print(f"16 runs, {label:13}  one thread {alone * 1e3:7.1f} ms, two threads {two * 1e3:7.1f} ms "
          f"({alone / two:.2f}x)")
