#!/usr/bin/python3
"""A library of RABBIT's walking gaits over average speeds, designed by
direct collocation (eom.optimize on examples/rabbit_walking.yaml, FROST's
problem) and scaled out on Dask, each gait warm-started from its neighbour's.

    /usr/bin/python3 examples/python/gait_library.py                   # LocalCluster, 0.2 ... 1.2 m/s
    /usr/bin/python3 examples/python/gait_library.py --speeds 0.3 1.0 8
    /usr/bin/python3 examples/python/gait_library.py --scheduler tcp://host:8786

Continuation in speed: the file's own guess solves the speed nearest its
0.75 m/s; from there two chains run outwards, one to the slower gaits and
one to the faster, each task warm-started from the optimum before it (a
Dask future passed to the next task: the two chains run side by side on two
workers). Every gait's HZD controller is written as a hybrid file and
eom.gait finds its periodic orbit and the spectral radius of its Poincaré
map. C-FROST built libraries of 1,331 Cassie gaits this way (Hereid et al.,
ICRA 2019). Writes gait_library.png (cost of transport and spectral radius
against speed) and gait_library.json (every gait: speed, step, duration,
cost, cost of transport, spectral radius, Bezier coefficients).
"""
import _eom_path  # noqa: F401  (Debian's python3 and build/python, when needed)
import argparse
import json
import math
import os
import sys
import tempfile
import time

import numpy as np

import eom

HERE = os.path.dirname(os.path.abspath(__file__))
RABBIT = os.path.join(HERE, "..", "rabbit_walking.yaml")
FILE_SPEED = 0.75  # the file's walking_speed, which its guess is made for


def design(system, speed, previous=None, folder=None):
    """One task: the optimal gait at `speed`, from the neighbour's optimum
    (or the file's guess), and its controller's stability. Plain data back."""
    start = time.perf_counter()
    s = system.with_parameters({"walking_speed": speed})
    warm = previous["optimum"] if previous and previous["converged"] else None
    folder = folder or tempfile.mkdtemp(prefix="eom-gait-library-")
    path = os.path.join(folder, f"rabbit_{speed:.4f}.yaml")
    opt = eom.optimize(s, warm_start=warm, write_hybrid=path)
    out = {"speed": speed, "converged": opt.converged, "status": opt.status, "cost": opt.cost,
           "duration": opt.duration, "step_length": opt.step_length, "cost_of_transport": opt.cost_of_transport,
           "peak_torque": opt.peak_torque, "iterations": opt.iterations, "solve_seconds": opt.seconds,
           "warm_started": warm is not None, "optimum": opt.phases if opt.converged else None,
           "alpha": np.asarray(opt.phases[0]["alpha"]).tolist() if opt.converged else None}
    out.update(spectral_radius=math.nan, stable=False, gait_period=math.nan, physical=False, violations=[])
    if opt.converged:
        try:
            # checks 'warn': an orbit that physics forbids (a toe that would slip) is reported, not raised
            g = eom.gait(opt.hybrid_file, checks="warn")
            out.update(spectral_radius=g.spectral_radius, stable=bool(g.stable), gait_period=g.period,
                       physical=not g.violations, violations=[v["message"] for v in g.violations])
        except (eom.ArgumentError, eom.IntegrationError, eom.GaitError) as e:
            out["gait_error"] = str(e)
    out["seconds"] = time.perf_counter() - start
    return out


def chains(speeds):
    """The speeds ordered for continuation: the one nearest the file's speed
    first, then the slower ones downwards and the faster ones upwards."""
    speeds = sorted(speeds)
    k = int(np.argmin([abs(v - FILE_SPEED) for v in speeds]))
    return speeds[k], list(reversed(speeds[:k])), speeds[k + 1:]


def run_dask(client, system, speeds, progress=None):
    from dask.distributed import as_completed
    shared = client.scatter(system, broadcast=True)
    seed, down, up = chains(speeds)
    first = client.submit(design, shared, seed, None, pure=False)
    futures = [first]
    for chain in (down, up):
        previous = first
        for v in chain:  # each task waits for its neighbour's optimum
            previous = client.submit(design, shared, v, previous, pure=False)
            futures.append(previous)
    results = []
    for done, future in enumerate(as_completed(futures), start=1):
        results.append(future.result())
        if progress:
            progress(done, len(futures), results[-1])
    return sorted(results, key=lambda r: r["speed"])


def plot(results, path):
    import matplotlib
    if "MPLBACKEND" not in os.environ:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ok = [r for r in results if r["converged"]]
    v = np.array([r["speed"] for r in ok])
    fig, (a, b) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    a.plot(v, [r["cost_of_transport"] for r in ok], "o-", color="tab:blue")
    a.set_ylabel("mechanical cost of transport\n(|work| / (m g distance))")
    for r in ok:
        a.annotate(f"{r['step_length']:.2f} m", (r["speed"], r["cost_of_transport"]), textcoords="offset points",
                   xytext=(0, 6), ha="center", fontsize=7)
    a.set_title(f"RABBIT: {len(ok)} of {len(results)} optimal gaits (FROST's problem; labels: step length)")
    rho = np.array([r["spectral_radius"] for r in ok])
    physical = np.array([r["physical"] for r in ok], dtype=bool)
    b.plot(v, rho, "-", color="tab:red", lw=1)
    b.plot(v[physical], rho[physical], "s", color="tab:red", label="the controller's orbit")
    if (~physical).any():
        b.plot(v[~physical], rho[~physical], "s", mfc="white", color="tab:red",
               label="its orbit breaks a physical check (a toe slips)")
    b.legend(loc="lower right", fontsize=8)
    b.axhline(1.0, color="k", lw=1, ls="--")
    b.set_ylabel("spectral radius of the Poincaré map\n(< 1: the HZD controller is stable)")
    b.set_xlabel("average speed (m/s)")
    if np.isfinite(rho).any():
        b.set_ylim(0, max(1.2, float(np.nanmax(rho)) * 1.1))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scheduler", help="address of a running Dask scheduler (default: a LocalCluster on this machine)")
    parser.add_argument("--workers", type=int, default=min(2, os.cpu_count() or 1), help="LocalCluster worker processes")
    parser.add_argument("--speeds", type=float, nargs=3, default=[0.2, 1.2, 11], metavar=("LOW", "HIGH", "COUNT"),
                        help="average speeds (m/s): COUNT from LOW to HIGH")
    parser.add_argument("--output", default="gait_library", help="writes OUTPUT.png and OUTPUT.json")
    args = parser.parse_args()
    low, high, count = args.speeds
    if not (0 < low <= high) or count < 1 or count != int(count):
        parser.error("--speeds LOW HIGH COUNT: 0 < LOW <= HIGH and a whole COUNT >= 1")
    speeds = [float(x) for x in np.linspace(low, high, int(count))]
    system = eom.load_hybrid(RABBIT)
    def progress(done, total, r):
        state = (f"cost of transport {r['cost_of_transport']:.4f}, spectral radius {r['spectral_radius']:.3f}"
                 if r["converged"] else r["status"])
        print(f"  [{done}/{total}] {r['speed']:.3f} m/s: {state} ({r['iterations']} iterations, {r['seconds']:.2f} s)",
              file=sys.stderr, flush=True)

    from dask.distributed import Client, LocalCluster
    if args.scheduler:
        client, cluster = Client(args.scheduler), None
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    workers = len(client.scheduler_info()["workers"])
    print(f"Dask: {len(speeds)} gaits on {workers} workers ({args.scheduler or 'LocalCluster'}), "
          f"continuation from {chains(speeds)[0]:.3f} m/s", file=sys.stderr)
    t0 = time.perf_counter()
    results = run_dask(client, system, speeds, progress)
    wall = time.perf_counter() - t0
    client.close()
    if cluster is not None:
        cluster.close()

    plot(results, args.output + ".png")
    with open(args.output + ".json", "w") as f:
        json.dump({"file": os.path.relpath(RABBIT), "workers": workers, "seconds": wall,
                   "gaits": [{k: v for k, v in r.items() if k != "optimum"} for r in results]}, f, indent=1)
    ok = [r for r in results if r["converged"]]
    stable = sum(r["stable"] for r in ok)
    print(f"{len(ok)} of {len(results)} gaits converged, {stable} with a stable HZD controller whose orbit is physical; "
          f"{wall:.1f} s on {workers} workers for {sum(r['seconds'] for r in results):.1f} s of tasks")
    print(f"{'speed':>8} {'step':>7} {'period':>7} {'cost':>10} {'CoT':>7} {'radius':>7}")
    for r in results:
        note = "" if r["converged"] else f"  {r['status']}"
        if r["converged"] and not r["physical"]:
            note = "  the controller's orbit: " + "; ".join(r["violations"] or [r.get("gait_error", "")])[:100]
        print(f"{r['speed']:8.3f} {r['step_length']:7.3f} {r['duration']:7.3f} {r['cost']:10.2f} "
              f"{r['cost_of_transport']:7.4f} {r['spectral_radius']:7.3f}{note}")
    print(f"library written to {args.output}.json, its plot to {args.output}.png")


if __name__ == "__main__":
    main()
