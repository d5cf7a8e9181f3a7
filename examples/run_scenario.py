#!/usr/bin/env python3
"""Runs one of the paper's scenarios on VirtualHuman.fmu through fmpy and draws its figures.

    python examples/run_scenario.py front|right|ground [--no-constraint] [--duration S]
                                    [--set name=value ...] [--out DIR] [--fmu PATH] [--no-html]

By default the scenario runs twice, with and without the motion constraint, so that the figures
show both side by side (--no-constraint: only the unconstrained run). Written to DIR (out/):
- <scenario>_constrained.csv, <scenario>_unconstrained.csv: the series every 10 ms (inputs,
  domain.radius, every output of the FMU);
- <scenario>_force.png: the hand task force norms over time;
- <scenario>_com.png: the CoM in the horizontal plane with the admissible sphere's boundary and
  the initial CoM, one panel per run (Fig. 6-8 of Liu et al., ROBIO 2011);
- <scenario>_snapshots.png: the body (its collision shapes and a stick figure) at several
  instants, front and side views (Fig. 5);
- <scenario>.html (unless --no-html): the runs replayed in 3-D side by side, one self-contained
  page (three.js and the data inlined; it loads nothing): the body from the URDF's visual
  shapes at every output instant, the hand targets, the CoM and its admissible sphere, the sole
  corners' contact forces; play, pause, a time slider, the speed, a readout of t,
  constraint.alpha and the hand forces; the mouse orbits, zooms and pans. Its viewer is built
  by scripts/setup.sh (exit status 1 if it is not).

Without the constraint the VH falls in `front` and `right`; the FMU's integrator then gives up
(fmi2Discard with fmi2Terminated) and the run ends early: that is reported and the files are
still written. Exit status: 0 done, 1 the FMU failed or is missing, 2 bad arguments (an unknown
parameter name or a bad value: the valid names are listed on stderr).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
import vhfmu  # noqa: E402

SNAPSHOT_INSTANTS = (0.0, 1.0, 2.0, 5.0, 10.0)  # s, as many as the run covers
RUN_LABELS = {True: "with constraint", False: "without constraint"}
RUN_FILES = {True: "constrained", False: "unconstrained"}


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("scenario", choices=vhfmu.SCENARIOS + ("push", "lift"))
    parser.add_argument("--no-constraint", action="store_true",
                        help="run only without the motion constraint")
    parser.add_argument("--duration", type=float, default=10.0, help="simulated time, s (10)")
    parser.add_argument("--set", dest="overrides", action="append", default=[], metavar="NAME=VALUE",
                        help="set an FMU parameter (repeatable)")
    parser.add_argument("--out", type=Path, default=Path("out"), help="output folder (out/)")
    parser.add_argument("--fmu", help="the FMU (default $VH_FMU or build/fmu/VirtualHuman.fmu)")
    parser.add_argument("--no-html", action="store_true",
                        help="do not write the 3-D replay page <scenario>.html")
    lift_group = parser.add_argument_group(
        "lift (S6): the body and the Box FMU coupled by the Python master (examples/cosim.py)")
    lift_group.add_argument("--box-fmu", help="the partner (default build/fmu/Box.fmu next to "
                                              "the body's FMU)")
    lift_group.add_argument("--box-mass", type=float, default=5.0, help="kg (5)")
    lift_group.add_argument("--step", type=float, default=1e-3,
                            help="the master's communication step, s (0.001)")
    lift_group.add_argument("--algorithm", choices=("jacobi", "gauss-seidel"), default="jacobi")
    push = parser.add_argument_group("push (S7): a horizontal force on the pelvis, standing")
    push.add_argument("--force", type=float, default=vhfmu.DEFAULT_PUSH_FORCE,
                      help=f"N ({vhfmu.DEFAULT_PUSH_FORCE:g})")
    push.add_argument("--push-duration", type=float, default=vhfmu.DEFAULT_PUSH_DURATION,
                      help=f"s ({vhfmu.DEFAULT_PUSH_DURATION:g})")
    push.add_argument("--push-start", type=float, default=vhfmu.DEFAULT_PUSH_START,
                      help=f"s ({vhfmu.DEFAULT_PUSH_START:g})")
    push.add_argument("--direction", type=float, default=0.0,
                      help="degrees from forward (+x), counter-clockwise seen from above: 90 pushes "
                           "to the left (0)")
    args = parser.parse_args(argv)
    if not args.duration > 0:
        parser.error("--duration must be positive")
    if args.scenario == "push":
        try:
            args.push = vhfmu.Push(args.force, args.direction, args.push_start, args.push_duration)
        except ValueError as e:
            parser.error(str(e))
    return args


# ---------------------------------------------------------------------------------- figures


def plot_forces(runs: dict, title: str, path: Path):
    """Hand task force norms over time, both hands, every run on one axes."""
    fig, ax = plt.subplots(figsize=(7, 4))
    for constrained, data in runs.items():
        style = "-" if constrained else "--"
        ax.plot(data["time"], data["force.lhand.norm"], style, color="tab:blue",
                label=f"left hand, {RUN_LABELS[constrained]}")
        ax.plot(data["time"], data["force.rhand.norm"], style, color="tab:red",
                label=f"right hand, {RUN_LABELS[constrained]}")
    # The unconstrained force is orders of magnitude larger: a log scale keeps both readable,
    # linear below 1 N because the constrained force goes to ~0.
    ax.set(xlabel="time (s)", ylabel="hand task force |F| (N)", yscale="symlog", title=title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_com(runs: dict, title: str, path: Path):
    """The CoM in the horizontal plane, one panel per run, in the paper's frame (x right,
    y forward: paper x = -y here, paper y = x here), with the sphere's boundary and the start."""
    fig, axes = plt.subplots(1, len(runs), figsize=(5.2 * len(runs), 5), squeeze=False)
    for ax, (constrained, data) in zip(axes[0], runs.items()):
        right, forward = -data["com.y"], data["com.x"]
        centre = (-data["target.com.y"][0], data["target.com.x"][0])
        radius = data["domain.radius"][0]
        ax.plot(right, forward, color="tab:green" if constrained else "tab:orange", label="CoM")
        ax.add_patch(plt.Circle(centre, radius, fill=False, ls="--", color="k",
                                label=f"admissible sphere (r = {radius:g} m)"))
        ax.plot(right[0], forward[0], "ko", ms=6, label="initial CoM")
        ax.plot(right[-1], forward[-1], "k^", ms=6, label=f"CoM at t = {data['time'][-1]:.2f} s")
        # Both the sphere and the whole path in view, square.
        xs = np.concatenate([right, [centre[0] - radius, centre[0] + radius]])
        ys = np.concatenate([forward, [centre[1] - radius, centre[1] + radius]])
        half = 0.6 * max(np.ptp(xs), np.ptp(ys), 2.5 * radius)
        mid = (0.5 * (xs.min() + xs.max()), 0.5 * (ys.min() + ys.max()))
        ax.set(xlim=(mid[0] - half, mid[0] + half), ylim=(mid[1] - half, mid[1] + half),
               aspect="equal", xlabel="CoM, right (m)", ylabel="CoM, forward (m)",
               title=RUN_LABELS[constrained])
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_push(runs: dict, push: "vhfmu.Push", path: Path):
    """S7: the pelvis force, the CoM's distance from its target against the sphere's radius,
    and the port work (the push's work on the body), over time."""
    fig, axes = plt.subplots(3, 1, figsize=(7, 7.5), sharex=True)
    for constrained, data in runs.items():
        style = "-" if constrained else "--"
        label = RUN_LABELS[constrained]
        force = np.hypot(data["interaction.pelvis.force.x"], data["interaction.pelvis.force.y"])
        axes[0].plot(data["time"], force, style, color="tab:purple", label=label)
        axes[1].plot(data["time"], data["com.distance"], style, color="tab:green", label=label)
        axes[2].plot(data["time"], data["energy.port_work"], style, color="tab:red", label=label)
    radius = next(iter(runs.values()))["domain.radius"][0]
    axes[1].axhline(radius, color="k", ls=":", label=f"sphere radius ({radius:g} m)")
    axes[0].set(ylabel="pelvis force (N)",
                title=f"push: {push.force:g} N for {push.duration:g} s at {push.direction:g} deg "
                      f"({push.impulse:g} N s)")
    axes[1].set(ylabel="|CoM - target| (m)")
    axes[2].set(ylabel="port work (J)", xlabel="time (s)")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_lift(runs: dict, radius: float, path: Path):
    """S6: the box's height, the grip forces on the hands, the CoM's distance from its target
    against the sphere's radius, and the port work of both units, with and without the body's
    interaction feedforward."""
    fig, axes = plt.subplots(4, 1, figsize=(7, 9.5), sharex=True)
    for feedforward, result in runs.items():
        body, box = result.data["body"], result.data["box"]
        style = "-" if feedforward else "--"
        label = "with feedforward" if feedforward else "without feedforward"
        axes[0].plot(box["time"], box["box.z"] - box["box.z"][0], style, color="tab:brown",
                     label=f"box, {label}")
        axes[0].plot(body["time"], body["lhand.z"] - body["lhand.z"][0], style, color="tab:blue",
                     lw=0.8, label=f"left hand, {label}")
        for hand, colour in (("lhand", "tab:blue"), ("rhand", "tab:red")):
            grip = np.sqrt(sum(box[f"interaction.{hand}.force.{a}"] ** 2 for a in "xyz"))
            axes[1].plot(box["time"], grip, style, color=colour, label=f"{hand}, {label}")
        axes[2].plot(body["time"], body["com.distance"], style, color="tab:green", label=label)
        axes[3].plot(body["time"], body["energy.port_work"], style, color="tab:red",
                     label=f"body, {label}")
        axes[3].plot(box["time"], box["energy.port_work"], style, color="tab:brown",
                     label=f"box, {label}")
        axes[3].plot(body["time"], body["energy.port_work"] + box["energy.port_work"], style,
                     color="k", lw=0.8, label=f"sum, {label}")
    axes[2].axhline(radius, color="k", ls=":", label=f"sphere radius ({radius:g} m)")
    result = next(iter(runs.values()))
    axes[0].set(ylabel="rise (m)", title=f"lift: the box in both hands, hand targets +0.2 m over "
                                         f"2 s ({result.algorithm}, {1e3 * result.step_size:g} ms)")
    axes[1].set(ylabel="grip force on hand (N)")
    axes[2].set(ylabel="|CoM - target| (m)")
    axes[3].set(ylabel="port work (J)", xlabel="time (s)")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def run_lift(args, fmu) -> int:
    """S6 through the Python master: the lift system (body + Box FMU, coupled by name) with and
    without the body's interaction feedforward; CSVs, the figure and the replay page."""
    from vhfmu import cosim_master, lift, ssd_read

    box_fmu = Path(args.box_fmu) if args.box_fmu else Path(fmu).with_name("Box.fmu")
    if not box_fmu.is_file():
        print(f"run_scenario: the partner FMU {box_fmu} does not exist (--box-fmu)",
              file=sys.stderr)
        return 1
    ssp = lift.make_lift_ssp(fmu, box_fmu, args.out / "lift.ssp", box_mass=args.box_mass)
    system = ssd_read.read_system(ssp)
    inputs = lift.lift_inputs(lift.parameter_set_targets(system))
    runs = {}
    for feedforward in (True, False):
        master = cosim_master.CosimMaster(system, step_size=args.step, algorithm=args.algorithm,
                                          inputs=inputs,
                                          parameters={lift.BODY: {lift.FEEDFORWARD: feedforward}})
        result = master.run(args.duration, vhfmu.OUTPUT_INTERVAL)
        runs[feedforward] = result
        tag = "feedforward" if feedforward else "no_feedforward"
        for unit, data in result.data.items():
            vhfmu.write_csv(args.out / f"lift_{tag}_{unit}.csv", data)
        body, box = result.data["body"], result.data["box"]
        print(f"lift, {'with' if feedforward else 'without'} feedforward: {args.duration:g} s in "
              f"{result.wall_time:.1f} s ({args.duration / result.wall_time:.1f}x real time); "
              f"box rose {box['box.z'][-1] - box['box.z'][0]:.3f} m; CoM at most "
              f"{1e3 * np.max(body['com.distance']):.1f} mm from its target; "
              f"{'fell' if body['status.fallen'].any() else 'did not fall'}; port work body "
              f"{body['energy.port_work'][-1]:.3f} J, box {box['energy.port_work'][-1]:.3f} J")
    plot_lift(runs, lift.domain_radius(system), args.out / "lift_box.png")
    print(f"figure: {args.out / 'lift_box.png'}; CSVs: {args.out}/lift_*_{{body,box}}.csv")
    if not args.no_html:
        page = args.out / "lift.html"
        body, box = runs[True].data["body"], runs[True].data["box"]
        replayed = [("with feedforward", {n: body[n] for n in body.dtype.names}, "feedforward")]
        try:
            written = lift.write_lift_page(page, fmu, box_fmu, replayed,
                                           {n: box[n] for n in box.dtype.names}, "lift (S6)")
        except vhfmu.ViewerBundleError as e:
            print(f"run_scenario: {e}", file=sys.stderr)
            return 1
        print(f"3-D replay: {page} ({written / 1e6:.1f} MB)")
    return 0


def snapshot_rows(data, instants) -> list:
    """Row indices of the samples nearest to each instant (clipped to the run's end)."""
    times = np.asarray(data["time"])
    rows = []
    for t in instants:
        i = int(np.argmin(np.abs(times - min(t, times[-1]))))
        if i not in rows:
            rows.append(i)
    return rows


def plot_snapshots(runs: dict, kinematics: vhfmu.UrdfKinematics, title: str, path: Path,
                   duration: float):
    """The body at several instants: per run a row of front views and a row of side views,
    one column per instant, with the CoM (x), the hand targets as the constraint shrank them
    (dots) and the original targets (+) where they are in view."""
    instants = [t for t in SNAPSHOT_INSTANTS if t <= duration + 1e-9]
    if len(instants) < 4:  # short runs: spread five instants over the run instead
        instants = list(np.linspace(0.0, duration, 5))
    q_names = [f"q[{i}]" for i in range(1, kinematics.nq + 1)]
    panels = []  # (row, column, run, sample index, view)
    for r, (constrained, data) in enumerate(runs.items()):
        for c, i in enumerate(snapshot_rows(data, instants)):
            for v, view in enumerate(vhfmu.VIEWS):
                panels.append((2 * r + v, c, constrained, i, view))
    ncols = max(p[1] for p in panels) + 1
    fig, axes = plt.subplots(2 * len(runs), ncols, figsize=(2.3 * ncols, 3.0 * 2 * len(runs)),
                             squeeze=False)
    bounds = {view: [] for view in vhfmu.VIEWS}
    for row, col, constrained, i, view in panels:
        data = runs[constrained]
        ax = axes[row][col]
        q = np.array([data[n][i] for n in q_names])
        bounds[view].append(vhfmu.draw_stick_figure(ax, kinematics, q, view))
        h, k = vhfmu.VIEWS[view]
        com = [data[f"com.{a}"][i] for a in "xyz"]
        ax.plot(com[h], com[k], "kx", ms=6)
        end = " (end)" if i == len(data["time"]) - 1 and data["time"][i] < duration - 1e-9 else ""
        ax.set_title(f"{RUN_LABELS[constrained]}\n{view}, t = {data['time'][i]:.2f} s{end}",
                     fontsize=8)
    # Same limits for every panel of a view, so that the postures compare.
    limits = {}
    for view, pts in bounds.items():
        pts = np.concatenate(pts)
        lo, hi = pts.min(axis=0) - 0.15, pts.max(axis=0) + 0.15
        limits[view] = (min(lo[1], 0.0) - 0.05, hi[1]), (lo[0], hi[0])
    axes_letters = "xyz"
    for row, col, constrained, i, view in panels:
        data, ax = runs[constrained], axes[row][col]
        (zlo, zhi), (hlo, hhi) = limits[view]
        h, k = vhfmu.VIEWS[view]
        ax.set_xlim(hlo, hhi)
        ax.set_ylim(zlo, zhi)
        ax.set_aspect("equal")
        ax.set_autoscale_on(False)  # the targets below must not stretch the view
        ax.axhline(0.0, color="0.6", lw=0.8)
        for hand, colour in (("lhand", "tab:blue"), ("rhand", "tab:red")):
            shrunk = [data[f"target.{hand}_constrained.{a}"][i] for a in axes_letters]
            target = [data[f"target.{hand}.{a}"][i] for a in axes_letters]
            ax.plot(shrunk[h], shrunk[k], ".", color=colour, ms=5)
            ax.plot(target[h], target[k], "+", color=colour, ms=7)
        xlabel, ylabel = vhfmu.VIEW_LABELS[view]
        ax.set_xlabel(xlabel, fontsize=7)
        ax.set_ylabel(ylabel, fontsize=7)
        ax.tick_params(labelsize=6)
    for row in axes:
        for ax in row:
            if not ax.has_data():
                ax.axis("off")
    # Panels as tall as the body needs at equal aspect: a panel's plotting area is its width
    # less the tick labels (~0.6 in), its height that times the data's aspect plus the titles.
    width = 2.3
    ratio = max((zhi - zlo) / (hhi - hlo) for (zlo, zhi), (hlo, hhi) in limits.values())
    fig.set_size_inches(width * ncols, ((width - 0.6) * ratio + 0.9) * len(axes) + 0.4)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# ---------------------------------------------------------------------------------- main


def main(argv=None) -> int:
    args = parse_args(sys.argv[1:] if argv is None else argv)
    fmu, md = vhfmu.open_fmu(args.fmu, "run_scenario")  # exits with status 1 if it is missing
    try:
        parameters = vhfmu.validate_parameters(md, vhfmu.parse_assignments(args.overrides))
    except ValueError as e:
        print(f"run_scenario: {e}", file=sys.stderr)
        if "valid parameters" not in str(e):
            print(vhfmu.describe_parameters(md), file=sys.stderr)
        return 2

    args.out.mkdir(parents=True, exist_ok=True)
    if args.scenario == "lift":
        try:
            return run_lift(args, fmu)
        except vhfmu.FmuRunError as e:
            print(f"run_scenario: the FMU failed: {e}", file=sys.stderr)
            return 1
    push = args.scenario == "push"
    try:
        pose = vhfmu.read_initial_pose(fmu, parameters)
        targets = (vhfmu.standing_targets(pose) if push
                   else vhfmu.scenario_targets(args.scenario, pose))
        session = vhfmu.FmuSession(fmu) if push else None
        runs = {}
        for constrained in ([False] if args.no_constraint else [True, False]):
            if push:  # the push through the pelvis port, set before every step
                result = vhfmu.push_run(session, args.push, targets, constrained, args.duration,
                                        parameters)
            else:
                result = vhfmu.simulate(fmu, targets, constrained, args.duration, parameters)
            runs[constrained] = result.data
            csv_path = args.out / f"{args.scenario}_{RUN_FILES[constrained]}.csv"
            vhfmu.write_csv(csv_path, result.data)
            m = vhfmu.run_metrics(result.data, result.data["domain.radius"][0])
            print(f"{args.scenario}, {RUN_LABELS[constrained]}: {len(result.data)} samples to "
                  f"t = {result.t_end:.2f} s in {result.wall_time:.1f} s; max CoM excursion "
                  f"{m['excursion_xy_over_radius']:.2f} x radius (horizontal), "
                  f"{'fell' if m['fell'] else 'did not fall'}, mean hand force "
                  f"{m['mean_hand_force']:.1f} N -> {csv_path}")
            if result.stopped_early:
                print(f"  note: {result.note()}; the files hold the run up to there")
    except vhfmu.FmuRunError as e:
        print(f"run_scenario: the FMU failed: {e}", file=sys.stderr)
        return 1
    finally:
        if push:
            session.close()

    title = (f"{args.scenario} (S{vhfmu.SCENARIOS.index(args.scenario) + 1})" if not push
             else "push (S7)")
    figures = ["com", "snapshots"]
    if push:
        plot_push(runs, args.push, args.out / "push_port_work.png")
        figures.insert(0, "port_work")
    else:
        plot_forces(runs, title, args.out / f"{args.scenario}_force.png")
        figures.insert(0, "force")
    plot_com(runs, title, args.out / f"{args.scenario}_com.png")
    kinematics = vhfmu.UrdfKinematics(parameters.get("model.urdf") or vhfmu.urdf_source(fmu))
    plot_snapshots(runs, kinematics, title, args.out / f"{args.scenario}_snapshots.png",
                   args.duration)
    print(f"figures: {', '.join(str(args.out / f'{args.scenario}_{k}.png') for k in figures)}")
    if not args.no_html:
        page = args.out / f"{args.scenario}.html"
        urdf_path = parameters.get("model.urdf")
        urdf = Path(urdf_path).read_bytes() if urdf_path else vhfmu.urdf_source(fmu)
        replayed = [(RUN_LABELS[constrained], {n: data[n] for n in data.dtype.names},
                     RUN_FILES[constrained]) for constrained, data in runs.items()]
        try:
            size = vhfmu.write_replay_page(page, urdf, replayed, title)
        except vhfmu.ViewerBundleError as e:
            print(f"run_scenario: {e}", file=sys.stderr)
            return 1
        print(f"3-D replay: {page} ({size / 1e6:.1f} MB)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
