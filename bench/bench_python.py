"""The Python package's benchmarks (issue 15 §7; bench/README.md): `make bench` runs this after
the C++ suite and prints its table. It measures; it asserts nothing (PASS/FAIL is informational
and the exit code is 0 unless something crashed).

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py [--out bench/python_results.json] [--quick]

Each figure is the median of 5 repetitions (3 with --quick). The scenario is s1-paper (sensors,
position estimator, the LESO of dlsdf's preset, 1 kHz physics, 500 Hz inner and 100 Hz outer
loop) with its horizon raised so that no episode ends inside a timed loop.
"""

import argparse
import json
import os
import platform
import statistics
import time

import numpy as np

import rotorlab
import rotorlab.env


def median_of(reps, fn):
    return statistics.median(fn() for _ in range(reps))


def bench_env_step(reps, steps):
    """QuadrotorEnv.step from a Python loop: control steps per second."""
    s = rotorlab.load_scenario("s1-paper", {"horizon_s": 1000})
    env = rotorlab.env.QuadrotorEnv(s)
    hover = np.array([s.get("airframe.mass_kg") * s.get("airframe.gravity_mps2"), 0, 0, 0])

    def once():
        # The usual loop: unpack, and start again when an episode ends (the held hover command
        # tumbles once S1's disturbance starts at 25 s, so episodes end inside the loop).
        env.reset(seed=1)
        step, reset = env.step, env.reset
        t0 = time.perf_counter()
        for _ in range(steps):
            obs, reward, terminated, truncated, info = step(hover)
            if terminated or truncated:
                reset()
        return steps / (time.perf_counter() - t0)

    return median_of(reps, once), env.periods * 2  # physics steps per control step


def bench_vecenv(reps, num_envs, threads, seconds):
    """VecEnv.step: physics steps per second over all envs."""
    s = rotorlab.load_scenario("s1-paper", {"horizon_s": 1000})
    vec = rotorlab.env.VecEnv(s, num_envs, threads=threads)
    hover = s.get("airframe.mass_kg") * s.get("airframe.gravity_mps2")
    vec.actions[:] = [hover, 0, 0, 0]
    physics_per_step = 10  # 1 kHz physics, 100 Hz control
    steps = max(5, int(seconds * 3e6 / (num_envs * physics_per_step)))

    cores = []

    def once():
        vec.reset(seed=1)
        a = vec.actions
        step = vec.step
        c0 = time.process_time()
        t0 = time.perf_counter()
        for _ in range(steps):
            step(a)
        wall = time.perf_counter() - t0
        cores.append((time.process_time() - c0) / wall)
        return steps * num_envs * physics_per_step / wall

    rate = median_of(reps, once)
    # CPU seconds of the process per wall second: how many cores the pool actually got.
    return rate, statistics.median(cores)


class Constant:
    """Does as little as a controller can: returns the same four numbers."""

    def __init__(self, u1):
        self.u = (u1, 0.0, 0.0, 0.0)

    def compute(self, obs):
        return self.u


def bench_controller_overhead(reps):
    """A Python controller's cost per call beyond its own work, in µs: the simulator's measured
    compute time (GIL, the obs dict of fresh arrays, the call, reading 4 floats) minus the same
    compute() called from Python on a typical obs."""
    s = rotorlab.load_scenario("s1-paper", {"horizon_s": 20})
    u1 = s.get("airframe.mass_kg") * s.get("airframe.gravity_mps2")

    def once():
        r = rotorlab.simulate(s, controller=Constant(u1))
        return r.summary["controller_compute_time"]["mean_us"]

    in_loop = median_of(reps, once)
    obs = {k: np.zeros(3) for k in ("position", "velocity", "euler", "body_rates", "position_ref",
                                     "velocity_ref", "acceleration_ref")}
    obs.update(t=0.0, outer_tick=True, yaw_ref=0.0, disturbance_estimate=np.zeros(6),
               truth={k: np.zeros(3) for k in ("position", "velocity", "euler", "body_rates")})
    c = Constant(u1)
    n = 200000

    def own():
        compute = c.compute
        t0 = time.perf_counter()
        for _ in range(n):
            compute(obs)
        return (time.perf_counter() - t0) / n * 1e6

    own_us = median_of(reps, own)
    # The loop's own overhead (range iteration) is part of `own`: an upper bound on the work.
    return in_loop, own_us, in_loop - own_us


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=None)
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    reps = 3 if args.quick else 5
    load = os.getloadavg()
    results = {"context": {"rotorlab": rotorlab.__version__, "python": platform.python_version(),
                           "numpy": np.__version__, "cpus": os.cpu_count(),
                           "load_average_at_start": load, "repetitions": reps}}
    rows = []

    env_rate, _ = bench_env_step(reps, 20000 if not args.quick else 5000)
    results["env_step_per_s"] = env_rate
    rows.append(("QuadrotorEnv.step, Python loop (s1-paper)", f"{env_rate:,.0f} steps/s",
                 f"{10 * env_rate:,.0f} physics/s", ">= 50,000 steps/s", env_rate >= 50000))

    vec = {}
    busy = False
    for n in (1, 64, 256, 1024):
        rate, cores = bench_vecenv(reps, n, 2, 0.6 if not args.quick else 0.2)
        vec[n] = {"physics_per_s": rate, "cores_used": cores}
        busy |= n > 1 and cores < 1.8
        rows.append((f"VecEnv.step, {n} envs, 2 threads", f"{rate:,.0f} physics/s",
                     f"{rate / 10 / n:,.0f} steps/s/env, {cores:.2f} cores used",
                     ">= 3,000,000 physics/s" if n == 256 else "-",
                     rate >= 3e6 if n == 256 else None))
    results["vecenv_threads2"] = {str(k): v for k, v in vec.items()}
    rate1, cores1 = bench_vecenv(reps, 256, 1, 0.6 if not args.quick else 0.2)
    results["vecenv_256_threads1"] = {"physics_per_s": rate1, "cores_used": cores1}
    rows.append(("VecEnv.step, 256 envs, 1 thread", f"{rate1:,.0f} physics/s",
                 f"x{vec[256]['physics_per_s'] / rate1:.2f} with 2 threads", "-", None))

    in_loop, own_us, overhead = bench_controller_overhead(reps)
    results["python_controller_us"] = {"measured_in_loop": in_loop, "own_work": own_us,
                                       "overhead": overhead}
    rows.append(("Python controller, overhead per call", f"{overhead:.2f} us",
                 f"{in_loop:.2f} us in the loop, {own_us:.2f} us own", "<= 3 us", overhead <= 3.0))

    print(f"\nrotorlab Python benchmarks: Python {platform.python_version()}, NumPy {np.__version__}, "
          f"{os.cpu_count()} CPUs, load average at start {load[0]:.2f}; median of {reps}")
    w = [max(len(r[i]) for r in rows) for i in range(4)]
    header = ("benchmark", "median", "also", "target")
    w = [max(w[i], len(header[i])) for i in range(4)]
    print(f"{header[0]:<{w[0]}}  {header[1]:>{w[1]}}  {header[2]:<{w[2]}}  {header[3]:<{w[3]}}  result")
    print("-" * (sum(w) + 16))
    for what, value, also, target, ok in rows:
        verdict = "" if ok is None else ("PASS" if ok else "FAIL")
        print(f"{what:<{w[0]}}  {value:>{w[1]}}  {also:<{w[2]}}  {target:<{w[3]}}  {verdict}")
    if load[0] > (os.cpu_count() or 1):
        print("(load above the core count: the figures are lower bounds of the speed)")
    if busy:
        print("(busy machine: the 2-thread pool got less than 1.8 cores, so its rows measure the "
              "scheduler's share, not the pool's scaling)")
    if args.out:
        with open(args.out, "w") as f:
            json.dump(results, f, indent=2)


if __name__ == "__main__":
    main()
