#!/usr/bin/python3
"""A gait study that scales out: the walking three-link biped's periodic gait
and its stability over a grid of torso mass x HZD gain (epsilon: the outputs
settle at about 1/epsilon per second), run as independent tasks on Dask.

    /usr/bin/python3 examples/python/gait_sweep.py                  # LocalCluster, 20 x 20 points
    /usr/bin/python3 examples/python/gait_sweep.py --scheduler tcp://host:8786
    /usr/bin/python3 examples/python/gait_sweep.py --serial         # also the plain loop, for the speed-up

Each task finds a fixed point of the Poincaré map (Newton) and its largest
eigenvalue. What is shipped: the HybridSystem once per worker (it pickles as
the text of its two files, a few kB; client.scatter(broadcast=True)), then
per task two numbers and the key of that copy; a small dict comes back.
Nothing in eom knows about Dask. Writes gait_sweep.png (the stability map)
and gait_sweep.json (every point).
"""
import _eom_path  # noqa: F401  (Debian's python3 and build/python, when needed)
import argparse
import json
import math
import os
import sys
import time

import numpy as np

import eom

HERE = os.path.dirname(os.path.abspath(__file__))
WALKING = os.path.join(HERE, "..", "three_link_walking.yaml")


def grid(masses=20, gains=20):
    """The sweep's points: torso mass (kg) x epsilon (s), row by row."""
    m = np.linspace(5.0, 40.0, masses)
    eps = np.linspace(0.02, 0.40, gains)
    return m, eps, [(float(a), float(b)) for a in m for b in eps]


def stability(system, m_torso, epsilon):
    """One task: the gait at one point. Runs on a worker; returns plain data."""
    start = time.perf_counter()
    s = system.with_parameters({"m_torso": m_torso})  # the HZD design follows the new torso
    s.set_controller_gains(0, epsilon=epsilon)
    out = {"m_torso": m_torso, "epsilon": epsilon}
    try:
        g = eom.gait(s)
        out.update(found=True, spectral_radius=g.spectral_radius, stable=bool(g.stable), speed=g.speed, period=g.period,
                   eigenvalues=[abs(complex(v)) for v in g.eigenvalues])
    except (eom.ArgumentError, eom.IntegrationError) as e:  # no gait here: it falls, or Newton finds none
        out.update(found=False, spectral_radius=math.nan, stable=False, error=str(e))
    out["seconds"] = time.perf_counter() - start
    return out


def run_serial(system, points, progress=None):
    results = []
    for k, (m, e) in enumerate(points):
        results.append(stability(system, m, e))
        if progress:
            progress(k + 1, len(points))
    return results


def run_dask(client, system, points, progress=None):
    """The sweep as len(points) tasks on a Dask client; results in point order."""
    from dask.distributed import as_completed
    shared = client.scatter(system, broadcast=True)  # one copy per worker, not one per task
    futures = client.map(stability, [shared] * len(points), [p[0] for p in points], [p[1] for p in points], pure=False)
    index = {f.key: k for k, f in enumerate(futures)}
    results = [None] * len(points)
    for done, future in enumerate(as_completed(futures), start=1):
        results[index[future.key]] = future.result()
        if progress:
            progress(done, len(points))
    return results


def plot(results, masses, gains, path):
    import matplotlib
    if "MPLBACKEND" not in os.environ:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rho = np.array([r["spectral_radius"] for r in results]).reshape(len(masses), len(gains))
    fig, ax = plt.subplots(figsize=(8, 6))
    from matplotlib.colors import TwoSlopeNorm
    shown = np.ma.masked_invalid(rho)
    cmap = plt.get_cmap("RdYlGn_r").copy()
    cmap.set_bad("0.6")
    finite = rho[np.isfinite(rho)]
    top = max(1.5, float(finite.max())) if finite.size else 1.5
    low = min(0.99, float(finite.min())) if finite.size else 0.5
    norm = TwoSlopeNorm(vmin=low, vcenter=1.0, vmax=top)  # green below 1 (stable), red above
    de = (gains[1] - gains[0]) / 2 if len(gains) > 1 else 0.01
    dm = (masses[1] - masses[0]) / 2 if len(masses) > 1 else 0.5
    image = ax.imshow(shown, origin="lower", aspect="auto", cmap=cmap, norm=norm,
                      extent=[gains[0] - de, gains[-1] + de, masses[0] - dm, masses[-1] + dm])
    if np.isfinite(rho).sum() > 3 and len(masses) > 1 and len(gains) > 1:
        ax.contour(gains, masses, np.nan_to_num(rho, nan=10.0), levels=[1.0], colors="k", linewidths=1.5)
    bar = fig.colorbar(image, ax=ax)
    bar.set_ticks([t for t in [round(low, 2), 0.9, 1.0, 1.5, 2, 3, 4, 5, 6, 8, 10] if low <= t <= top])
    bar.set_label("spectral radius of the Poincaré map (< 1: stable)")
    ax.set_xlabel("HZD gain epsilon (s)")
    ax.set_ylabel("torso mass (kg)")
    stable = sum(r["stable"] for r in results)
    ax.set_title(f"three-link biped walking: {stable} of {len(results)} gaits stable\n"
                 "black line: spectral radius 1; grey: no gait found")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scheduler", help="address of a running Dask scheduler (default: a LocalCluster on this machine)")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="LocalCluster worker processes")
    parser.add_argument("--masses", type=int, default=20, help="torso masses in the grid")
    parser.add_argument("--gains", type=int, default=20, help="epsilons in the grid")
    parser.add_argument("--serial", action="store_true", help="also run the plain loop, to report the speed-up")
    parser.add_argument("--output", default="gait_sweep", help="writes OUTPUT.png and OUTPUT.json")
    args = parser.parse_args()

    masses, gains, points = grid(args.masses, args.gains)
    system = eom.load_hybrid(WALKING)
    tty = sys.stderr.isatty()

    def progress(done, total):
        if tty or done == total or done % max(1, total // 10) == 0:
            print(f"\r  {done}/{total} points", end="" if tty and done < total else "\n", file=sys.stderr, flush=True)

    report = {"points": len(points)}
    if args.serial:
        print(f"serial loop over {len(points)} points", file=sys.stderr)
        t0 = time.perf_counter()
        serial = run_serial(system, points, progress)
        report["serial_seconds"] = time.perf_counter() - t0

    from dask.distributed import Client, LocalCluster
    if args.scheduler:
        client = Client(args.scheduler)
        cluster = None
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    workers = len(client.scheduler_info()["workers"])
    print(f"Dask: {len(points)} tasks on {workers} workers ({args.scheduler or 'LocalCluster'})", file=sys.stderr)
    t0 = time.perf_counter()
    results = run_dask(client, system, points, progress)
    wall = time.perf_counter() - t0
    client.close()
    if cluster is not None:
        cluster.close()

    busy = sum(r["seconds"] for r in results)
    report.update(workers=workers, dask_seconds=wall, task_seconds=busy,
                  overhead_per_task_ms=1e3 * max(0.0, wall * workers - busy) / len(points))
    if args.serial:
        report["speedup"] = report["serial_seconds"] / wall
        report["agrees_with_serial"] = all(
            (math.isnan(a["spectral_radius"]) and math.isnan(b["spectral_radius"])) or
            abs(a["spectral_radius"] - b["spectral_radius"]) <= 1e-9 * max(1.0, abs(b["spectral_radius"]))
            for a, b in zip(results, serial))
    plot(results, masses, gains, args.output + ".png")
    with open(args.output + ".json", "w") as f:
        json.dump({"report": report, "masses": masses.tolist(), "gains": gains.tolist(), "results": results}, f, indent=1)

    stable = sum(r["stable"] for r in results)
    found = sum(r["found"] for r in results)
    print(f"{found} of {len(points)} points have a gait, {stable} stable")
    print(f"Dask: {wall:.2f} s on {workers} workers for {busy:.2f} s of tasks; "
          f"overhead {report['overhead_per_task_ms']:.2f} ms per task")
    if args.serial:
        print(f"serial loop: {report['serial_seconds']:.2f} s; speed-up {report['speedup']:.2f}x; "
              f"results {'agree' if report['agrees_with_serial'] else 'DIFFER'}")
    print(f"stability map written to {args.output}.png, every point to {args.output}.json")


if __name__ == "__main__":
    main()
